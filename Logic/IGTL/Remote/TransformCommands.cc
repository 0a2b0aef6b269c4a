#include "IGTL/Remote/TransformCommands.h"

#include <Eigen/LU>
#include <algorithm>
#include <cctype>
#include <cmath>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/MatrixText.h"
#include "Core/Geometry/TransformName.h"

namespace emtrust {

TransformRepository::TransformRepository(std::vector<CoordinateDefinition> definitions,
                                         std::vector<std::string> measured, Changed changed)
    : measured_(std::move(measured)), changed_(std::move(changed)) {
  for (CoordinateDefinition& definition : definitions) {
    entries_.push_back({std::move(definition), true});
  }
}

std::optional<TransformRepository::Entry> TransformRepository::Get(const std::string& name) const {
  TransformName wanted;
  if (!TransformName::TryParse(name, &wanted)) return std::nullopt;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const Entry& entry : entries_) {
    const CoordinateDefinition& d = entry.definition;
    if (d.from == wanted.from && d.to == wanted.to) return entry;
    if (d.from == wanted.to && d.to == wanted.from) {
      Entry inverse = entry;
      inverse.definition.from = wanted.from;
      inverse.definition.to = wanted.to;
      inverse.definition.matrix = d.matrix.inverse();
      return inverse;
    }
  }
  return std::nullopt;
}

void TransformRepository::Update(const CoordinateDefinition& definition, bool persistent) {
  const std::string name = definition.from + "To" + definition.to;
  const std::string inverse = definition.to + "To" + definition.from;
  for (const std::string& measured : measured_) {
    if (measured == name || measured == inverse) {
      throw InputError("UpdateTransform", name, "a CoordinateDefinition",
                       "a transform the devices measure");
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Entry> updated = entries_;
  const auto same = std::find_if(updated.begin(), updated.end(), [&](const Entry& e) {
    return (e.definition.from == definition.from && e.definition.to == definition.to) ||
           (e.definition.from == definition.to && e.definition.to == definition.from);
  });
  if (same != updated.end()) {
    *same = {definition, persistent};
  } else {
    updated.push_back({definition, persistent});
  }
  if (changed_) {
    std::vector<CoordinateDefinition> definitions;
    for (const Entry& entry : updated) definitions.push_back(entry.definition);
    changed_(definitions);
  }
  entries_ = std::move(updated);
}

namespace {

// A rotation times a positive scale per axis (PLUS's ImageToProbe holds the pixel size), with
// 0 0 0 1 below: what every served chain and image can be built from.
bool IsScaledRotation(const Eigen::Matrix4d& m) {
  if (!m.allFinite() || !m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1))) return false;
  const Eigen::Matrix3d a = m.topLeftCorner<3, 3>();
  for (int i = 0; i < 3; ++i) {
    if (a.col(i).norm() <= 0.0) return false;
    for (int j = i + 1; j < 3; ++j) {
      if (std::abs(a.col(i).dot(a.col(j))) > 1e-4 * a.col(i).norm() * a.col(j).norm()) {
        return false;
      }
    }
  }
  return a.determinant() > 0.0;
}

const std::string& Required(const RemoteCommand& command, const char* attribute) {
  const std::string* value = command.Attribute(attribute);
  if (!value || value->empty()) {
    throw InputError(command.name, attribute, "the attribute", "none");
  }
  return *value;
}

CommandReply GetTransform(const TransformRepository& repository, const RemoteCommand& command) {
  const std::string& name = Required(command, "TransformName");
  const std::string base = "GetTransform (" + name + ")";
  const std::optional<TransformRepository::Entry> entry = repository.Get(name);
  if (!entry) return CommandReply::Failure(base + ": not among the CoordinateDefinitions");
  const CoordinateDefinition& d = entry->definition;
  const std::string value = FormatMatrix16(d.matrix);
  const std::string persistent = entry->persistent ? "true" : "false";
  const std::string error = d.error ? FormatNumber(*d.error) : "";
  // As PlusServer words it for header-v1 clients, whose reply has the Message alone.
  const std::string message = base + " <name=\"" + name + "\" value=\"" + value +
                              "\" persistent=\"" + persistent + "\" date=\"" + d.date +
                              "\" error=\"" + error + "\"/>";
  return CommandReply::Success(
      message, {{name, value}, {"persistent", persistent}, {"date", d.date}, {"error", error}});
}

CommandReply UpdateTransform(TransformRepository& repository, const RemoteCommand& command) {
  const std::string& name = Required(command, "TransformName");
  TransformName parsed;
  if (!TransformName::TryParse(name, &parsed)) {
    throw InputError(command.name, "TransformName", "a name AToB", name);
  }
  CoordinateDefinition definition;
  definition.from = parsed.from;
  definition.to = parsed.to;
  const std::string& value = Required(command, "TransformValue");
  if (!ParseMatrix16(value, &definition.matrix) || !IsScaledRotation(definition.matrix)) {
    throw InputError(command.name, "TransformValue",
                     "16 numbers: a rotation times a positive scale per axis, 0 0 0 1 below",
                     value);
  }
  if (const std::string* error = command.Attribute("TransformError")) {
    double number = 0.0;
    if (!ParseNumber(*error, &number) || number < 0.0) {
      throw InputError(command.name, "TransformError", "a number of at least 0", *error);
    }
    definition.error = number;
  }
  if (const std::string* date = command.Attribute("TransformDate")) definition.date = *date;
  const std::string* persistent = command.Attribute("TransformPersistent");
  repository.Update(definition, !persistent || !EqualsIgnoringCase(*persistent, "false"));
  return CommandReply::Success("UpdateTransform (" + name +
                               ") completed successfully (held in memory; the device-set file "
                               "is not rewritten)");
}

}  // namespace

void AddTransformCommands(CommandDispatcher* dispatcher,
                          std::shared_ptr<TransformRepository> repository) {
  dispatcher->Add("GetTransform", [repository](const RemoteCommand& command) {
    return GetTransform(*repository, command);
  });
  dispatcher->Add("UpdateTransform", [repository](const RemoteCommand& command) {
    return UpdateTransform(*repository, command);
  });
}

}  // namespace emtrust
