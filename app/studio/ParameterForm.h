#pragma once
// A form generated from a step's ParameterSchema: spin boxes with ranges and
// units, check boxes, combo boxes for choices, line edits for text; the
// description is each field's tooltip. Each editor's objectName is the
// parameter name (tests and scripts find them by it).
#include "pipeline/Parameter.h"
#include <QWidget>
#include <map>

class QFormLayout;

namespace sf::studio {

class ParameterForm : public QWidget {
  Q_OBJECT
public:
  explicit ParameterForm(QWidget* parent = nullptr);

  // Rebuilds the editors for `schema`, showing `values` (defaults where unset).
  void setSchema(const ParameterSchema& schema, const ParameterSet& values);
  // Every parameter's current value.
  ParameterSet values() const;
  int fieldCount() const { return int(editors_.size()); }

signals:
  void valuesChanged();

private:
  QWidget* createEditor(const ParameterSpec& spec, const ParameterValue& value);
  ParameterValue editorValue(const ParameterSpec& spec, QWidget* editor) const;

  QFormLayout* layout_;
  ParameterSchema schema_;
  std::map<std::string, QWidget*> editors_;
};

}  // namespace sf::studio
