#pragma once

#include <string>

namespace emtrust::testing {

// Folder of the real PLUS recordings: $EMTRUST_PLUS_DATA, else ../shared/data/plus beside
// the source tree.
std::string PlusDataFolder();

// Full path of `fileName` in PlusDataFolder(), or "" when it is not there.
std::string FindPlusDataFile(const std::string& fileName);

// Message for a test that skips because the file is absent: says where to get it.
std::string PlusDataMissingMessage(const std::string& fileName);

}  // namespace emtrust::testing

// Skips the current test, with a message saying where to get the data, when `fileName` is not
// in the PLUS data folder; otherwise declares `const std::string variable` with its path.
#define EMTRUST_REQUIRE_PLUS_DATA(variable, fileName)                          \
  const std::string variable = ::emtrust::testing::FindPlusDataFile(fileName); \
  if (variable.empty()) {                                                      \
    GTEST_SKIP() << ::emtrust::testing::PlusDataMissingMessage(fileName);      \
  }
