// What every fuzz target allows: documented input errors. Anything else (a
// crash, a sanitizer report, another exception) is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "eom/algorithm/check.hpp"
#include "eom/io/error.hpp"
#include "eom/io/expression.hpp"

#define EOM_FUZZ_ALLOWED_ERRORS                 \
  catch (const eom::InputError&) {              \
  }                                             \
  catch (const eom::ExpressionError&) {         \
  }
