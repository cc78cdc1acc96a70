#pragma once
// A database path in the test's temporary directory, with any file (and WAL journal) of that name
// from an earlier run removed.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace pcrit {

inline std::string temp_db(const std::string& name) {
  const std::string p = ::testing::TempDir() + name;
  for (const char* suffix : {"", "-wal", "-shm"}) std::remove((p + suffix).c_str());
  return p;
}

}  // namespace pcrit
