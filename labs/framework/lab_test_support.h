// What every lab's tests share: the table of the implementation under test (or of the
// reference), failing the test with the registry's message when it cannot be had.
#pragma once

#include "labs.h"

#include <rlab/base/expected.h>

#include <doctest/doctest.h>

namespace rlab::labs {

template <class Table>
Table require_table(Expected<Table> table) {
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  return *table;
}

}  // namespace rlab::labs
