// Julian dates of calendar dates (Meeus, "Astronomical Algorithms", Ch. 7).
#include <gtest/gtest.h>

#include <stdexcept>

#include "tecs/plant/epoch.hpp"

namespace tecs::plant {
namespace {

// Published values; the arithmetic is exact in double to ~1e-9 day (0.1 ms), the tolerance.
TEST(Epoch, JulianDatesOfPublishedExamples) {
  EXPECT_NEAR(julian_date(2000, 1, 1, 12, 0, 0.0), 2451545.0, 1e-9);      // J2000.0
  EXPECT_NEAR(julian_date(1957, 10, 4, 19, 26, 24.0), 2436116.31, 1e-9);  // Meeus Example 7.a (Oct 4.81)
  EXPECT_NEAR(julian_date(1987, 1, 27, 0, 0, 0.0), 2446822.5, 1e-9);      // Meeus Table 7.A
  EXPECT_NEAR(julian_date(1988, 6, 19, 12, 0, 0.0), 2447332.0, 1e-9);
  EXPECT_NEAR(julian_date(1958, 1, 1, 0, 0, 0.0), kJulianDate1958, 1e-9);
}

TEST(Epoch, Iso8601TextGivesTheSameDate) {
  EXPECT_NEAR(julian_date_from_iso8601("2017-01-01T00:00:00Z"), 2457754.5, 1e-9);
  EXPECT_NEAR(julian_date_from_iso8601("2000-03-01T06:00:00Z"), julian_date(2000, 3, 1, 6, 0, 0.0), 1e-9);
  EXPECT_THROW(julian_date_from_iso8601("2017-01-01 00:00:00"), std::invalid_argument);
}

}  // namespace
}  // namespace tecs::plant
