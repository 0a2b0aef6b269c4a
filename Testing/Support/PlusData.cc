#include "Support/PlusData.h"

#include <cstdlib>
#include <fstream>

namespace emtrust::testing {

std::string PlusDataFolder() {
  const char* fromEnvironment = std::getenv("EMTRUST_PLUS_DATA");
  if (fromEnvironment != nullptr && *fromEnvironment != '\0') return fromEnvironment;
  return EMTRUST_DEFAULT_PLUS_DATA;
}

std::string FindPlusDataFile(const std::string& fileName) {
  const std::string path = PlusDataFolder() + "/" + fileName;
  return std::ifstream(path).good() ? path : std::string();
}

std::string PlusDataMissingMessage(const std::string& fileName) {
  return fileName + " not found in " + PlusDataFolder() +
         ": set EMTRUST_PLUS_DATA to a folder holding the PLUS toolkit's test data "
         "(PlusLibData, folder TestImages, from the PLUS project's public repositories)";
}

}  // namespace emtrust::testing
