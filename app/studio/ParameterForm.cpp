#include "ParameterForm.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <climits>
#include <cmath>

namespace sf::studio {
namespace {

bool bounded(const ParameterSpec& spec) { return spec.minimum != spec.maximum; }

QString tooltipFor(const ParameterSpec& spec) {
  QString tip = QString::fromStdString(spec.description);
  if (bounded(spec) && (spec.type == ParameterType::Int || spec.type == ParameterType::Double))
    tip += QString("\nRange: %1 .. %2 %3")
               .arg(spec.minimum)
               .arg(spec.maximum)
               .arg(QString::fromStdString(spec.unit));
  tip += QString("\nDefault: %1").arg(QString::fromStdString(formatParameterValue(spec.defaultValue)));
  return tip;
}

template <class T>
T valueAs(const ParameterValue& value, T fallback) {
  if (const T* v = std::get_if<T>(&value)) return *v;
  if (const int* i = std::get_if<int>(&value)) return T(*i);
  if (const double* d = std::get_if<double>(&value)) return T(*d);
  return fallback;
}

QString labelFor(const ParameterSpec& spec) {
  QString text = QString::fromStdString(spec.name);
  text.replace('_', ' ');
  return text;
}

}  // namespace

ParameterForm::ParameterForm(QWidget* parent) : QWidget(parent), layout_(new QFormLayout(this)) {
  layout_->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
}

void ParameterForm::setSchema(const ParameterSchema& schema, const ParameterSet& values) {
  while (layout_->rowCount() > 0) layout_->removeRow(0);
  editors_.clear();
  schema_ = schema;
  if (schema.empty()) layout_->addRow(new QLabel(tr("This step has no parameters.")));
  for (const ParameterSpec& spec : schema) {
    auto it = values.values().find(spec.name);
    QWidget* editor = createEditor(spec, it != values.values().end() ? it->second : spec.defaultValue);
    editor->setObjectName(QString::fromStdString(spec.name));
    editor->setToolTip(tooltipFor(spec));
    auto* label = new QLabel(labelFor(spec));
    label->setToolTip(editor->toolTip());
    layout_->addRow(label, editor);
    editors_[spec.name] = editor;
  }
}

QWidget* ParameterForm::createEditor(const ParameterSpec& spec, const ParameterValue& value) {
  const QString suffix = spec.unit.empty() ? QString() : " " + QString::fromStdString(spec.unit);
  switch (spec.type) {
    case ParameterType::Bool: {
      auto* box = new QCheckBox;
      box->setChecked(valueAs<bool>(value, false));
      connect(box, &QCheckBox::toggled, this, &ParameterForm::valuesChanged);
      return box;
    }
    case ParameterType::Int: {
      auto* spin = new QSpinBox;
      const bool hasRange = bounded(spec);
      spin->setRange(hasRange ? int(std::max(spec.minimum, double(INT_MIN))) : INT_MIN,
                     hasRange ? int(std::min(spec.maximum, double(INT_MAX))) : INT_MAX);
      spin->setSuffix(suffix);
      spin->setValue(valueAs<int>(value, 0));
      connect(spin, &QSpinBox::valueChanged, this, &ParameterForm::valuesChanged);
      return spin;
    }
    case ParameterType::Double: {
      auto* spin = new QDoubleSpinBox;
      spin->setDecimals(3);
      spin->setRange(bounded(spec) ? spec.minimum : -1e12, bounded(spec) ? spec.maximum : 1e12);
      const double span = bounded(spec) ? spec.maximum - spec.minimum : 10.0;
      spin->setSingleStep(std::pow(10.0, std::floor(std::log10(std::max(span, 1e-3)))) / 10.0);
      spin->setSuffix(suffix);
      spin->setValue(valueAs<double>(value, 0.0));
      connect(spin, &QDoubleSpinBox::valueChanged, this, &ParameterForm::valuesChanged);
      return spin;
    }
    case ParameterType::Choice: {
      auto* combo = new QComboBox;
      for (const std::string& choice : spec.choices) combo->addItem(QString::fromStdString(choice));
      if (const auto* text = std::get_if<std::string>(&value))
        combo->setCurrentText(QString::fromStdString(*text));
      connect(combo, &QComboBox::currentIndexChanged, this, &ParameterForm::valuesChanged);
      return combo;
    }
    case ParameterType::String:
    default: {
      auto* edit = new QLineEdit;
      if (const auto* text = std::get_if<std::string>(&value))
        edit->setText(QString::fromStdString(*text));
      connect(edit, &QLineEdit::editingFinished, this, &ParameterForm::valuesChanged);
      return edit;
    }
  }
}

ParameterValue ParameterForm::editorValue(const ParameterSpec& spec, QWidget* editor) const {
  switch (spec.type) {
    case ParameterType::Bool: return static_cast<QCheckBox*>(editor)->isChecked();
    case ParameterType::Int: return static_cast<QSpinBox*>(editor)->value();
    case ParameterType::Double: return static_cast<QDoubleSpinBox*>(editor)->value();
    case ParameterType::Choice:
      return static_cast<QComboBox*>(editor)->currentText().toStdString();
    case ParameterType::String:
    default: return static_cast<QLineEdit*>(editor)->text().toStdString();
  }
}

ParameterSet ParameterForm::values() const {
  ParameterSet set;
  for (const ParameterSpec& spec : schema_) {
    auto it = editors_.find(spec.name);
    if (it != editors_.end()) set.set(spec.name, editorValue(spec, it->second));
  }
  return set;
}

}  // namespace sf::studio
