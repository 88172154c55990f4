// A command that must fail cleanly: exit status 2, nothing on stdout, one
// line on stderr containing `message`.
#pragma once

#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "support/run_command.hpp"

namespace eom::test {

struct BadRun {
  const char* name;
  std::string args;
  const char* message;
};

inline void PrintTo(const BadRun& b, std::ostream* os) { *os << b.name; }

inline void expect_clean_failure(const BadRun& bad) {
  const CommandResult r = run_eom(bad.args);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(bad.message), std::string::npos) << r.err;
}

}  // namespace eom::test
