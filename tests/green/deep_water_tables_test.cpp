// The deep-water tables the library ships (fitted at build time, green/deep_water_tables.hpp)
// against a fresh fit in this process: the same doubles. The kernel's accuracy with them is
// tested against the long-double reference in deep_water_test.cpp.
#include "green/deep_water_tables.hpp"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

namespace hydrobem::green::detail {
namespace {

TEST(DeepWaterTables, ShippedTablesAreTheFitDoubleForDouble) {
  // On the machine that built them the doubles are identical; elsewhere glibc may pick other
  // exp/log variants (within 1 ulp), so the bound is a few ulps of the largest coefficients
  // (|c| < 100), far below the kernel's 6e-8: an old, stale or mangled table fails it.
  constexpr double kUlps = 1e-12;
  const auto fitted = fit_deep_water_tables();
  std::array<double, deep_water_table_doubles> raw;
  std::memcpy(raw.data(), static_cast<const void*>(fitted.get()), sizeof(DeepWaterTables));
  std::size_t identical = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    ASSERT_TRUE(std::isfinite(deep_water_table_data[i])) << "double " << i;
    if (raw[i] == deep_water_table_data[i]) ++identical;
    worst = std::max(worst, std::abs(raw[i] - deep_water_table_data[i]));
  }
  EXPECT_LE(worst, kUlps) << identical << " of " << raw.size() << " doubles identical";
  RecordProperty("identical_doubles", static_cast<int>(identical));
}

}  // namespace
}  // namespace hydrobem::green::detail
