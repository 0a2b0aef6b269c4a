#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "IGTL/Remote/CommandDispatcher.h"
#include "IO/Config/PlusConfiguration.h"

namespace emtrust {

// The device set's CoordinateDefinitions as GetTransform reads them and UpdateTransform changes
// them, in memory (the device-set file stays as it is). Thread-safe.
class TransformRepository {
 public:
  // Told of every update with all definitions; refuses it by throwing InputError.
  using Changed = std::function<void(const std::vector<CoordinateDefinition>&)>;
  // `measured`: the transforms the devices measure, which UpdateTransform refuses to fix.
  TransformRepository(std::vector<CoordinateDefinition> definitions,
                      std::vector<std::string> measured, Changed changed = nullptr);

  struct Entry {
    CoordinateDefinition definition;  // in the direction asked for
    bool persistent = true;
  };
  // "AToB" as defined, or the inverse of a "BToA"; nullopt when neither is.
  std::optional<Entry> Get(const std::string& name) const;
  // Replaces the definition of either direction, or adds it. Throws InputError for a measured
  // transform, or when `changed` refuses (the repository is then as it was).
  void Update(const CoordinateDefinition& definition, bool persistent);

 private:
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
  std::vector<std::string> measured_;
  Changed changed_;
};

// GetTransform (TransformName) and UpdateTransform (TransformName; TransformValue, 16 numbers
// row-major, a rotation times a positive scale per axis as PLUS calibrations are;
// TransformPersistent, TransformError, TransformDate) as PlusServer answers them (PlusLib's
// vtkPlusGetTransformCommand and vtkPlusUpdateTransformCommand; the words are ours).
void AddTransformCommands(CommandDispatcher* dispatcher,
                          std::shared_ptr<TransformRepository> repository);

}  // namespace emtrust
