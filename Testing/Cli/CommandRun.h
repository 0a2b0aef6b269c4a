#pragma once

#include <filesystem>
#include <string>

namespace emtrust::testing {

// Runs `emtrust <arguments>` (the binary under test, EMTRUST_EXECUTABLE) through the shell and
// returns its standard output and error together; `*exitCode` is its exit status, −1 when it
// did not exit normally.
std::string RunEmtrust(const std::string& arguments, int* exitCode);

// A file in GoogleTest's temporary folder, named for this test program (`prefix`) and process,
// so that programs running side by side under CTest never share one.
std::filesystem::path TempPath(const std::string& prefix, const std::string& name);

// The number after "key": in a one-line JSON object; NaN when the key is absent.
double JsonNumber(const std::string& json, const std::string& key);

}  // namespace emtrust::testing
