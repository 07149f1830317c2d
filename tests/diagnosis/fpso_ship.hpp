#pragma once
// The FPSO of tests/data/wamit/07 as the diagnosis tests use it: tests/experiments/fpso_model.hpp's
// cached model, named in hydrobem::diagnosis::testing.
#include "tests/experiments/folder_fixture.hpp"
#include "tests/experiments/fpso_model.hpp"

namespace hydrobem::diagnosis::testing {

using experiments::testing::fpso_hydrodynamics;
using experiments::testing::fpso_ship;
using experiments::testing::kFpsoTables;
using experiments::testing::kTestData;
using hydrobem::test::input_error_of;

}  // namespace hydrobem::diagnosis::testing
