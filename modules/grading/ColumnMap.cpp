#include "grading/ColumnMap.h"
#include "core/Error.h"
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <cctype>

namespace sf::grading {

std::string lowerCase(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

ColumnMap ColumnMap::ansur() {
  ColumnMap map;
  map.add("chestcircumference", {"bust", 1.0});
  map.add("waistcircumference", {"waist_navel", 1.0});
  map.add("buttockcircumference", {"hip", 1.0});
  map.add("stature", {"stature", 1.0});
  map.add("weightkg", {"body_mass_kg", 0.1});
  return map;
}

ColumnMap ColumnMap::fromJson(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly)) throwBadUsage("cannot read the column map '" + path + "'");
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
  const std::string hint = "expected {\"column\": \"size\"} or {\"column\": {\"size\": \"size\", \"scale\": 0.1}}";
  if (!doc.isObject()) throwBadInput(path, "not a JSON object: " + error.errorString().toStdString(), hint);
  ColumnMap map;
  const QJsonObject root = doc.object();
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string column = it.key().toStdString();
    ColumnTarget target;
    if (it.value().isString()) {
      target.size = it.value().toString().toStdString();
    } else if (it.value().isObject() && it.value().toObject().value("size").isString()) {
      const QJsonObject o = it.value().toObject();
      target.size = o.value("size").toString().toStdString();
      target.scale = o.value("scale").toDouble(1.0);
    }
    if (target.size.empty() || !(target.scale > 0))
      throwBadInput(path, "column '" + column + "' has no size name or a scale that is not positive", hint);
    map.add(column, target);
  }
  return map;
}

ColumnMap ColumnMap::fromSpec(const std::string& spec) {
  return lowerCase(spec) == "ansur" ? ansur() : fromJson(spec);
}

void ColumnMap::add(const std::string& column, ColumnTarget target) {
  entries_[lowerCase(column)] = std::move(target);
}

std::optional<ColumnTarget> ColumnMap::find(const std::string& column) const {
  const auto it = entries_.find(lowerCase(column));
  if (it == entries_.end()) return std::nullopt;
  return it->second;
}

}  // namespace sf::grading
