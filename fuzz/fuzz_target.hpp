// What every fuzz target allows: documented input errors. Anything else (a
// crash, a sanitizer report, another exception) is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "eom/core/check.hpp"
#include "eom/core/error.hpp"
#include "eom/symbolic/expression.hpp"

#define EOM_FUZZ_ALLOWED_ERRORS                 \
  catch (const eom::InputError&) {              \
  }                                             \
  catch (const eom::ExpressionError&) {         \
  }
