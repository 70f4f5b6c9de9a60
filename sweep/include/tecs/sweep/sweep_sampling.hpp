#pragma once
// The random numbers of a random sample: a counter-based draw, so that case i's values depend
// only on (seed, i, axis), not on the order the cases run in or on how many there are.
// SplitMix64's finaliser (Steele, Lea, Flood 2014) mixes the three into 64 bits; the top 53
// make a double in [0, 1). Written out here rather than taken from <random>, whose
// distributions may differ between standard libraries.

#include <cstddef>
#include <cstdint>

namespace tecs::sweep {

//! A uniform draw in [0, 1) for (seed, case, axis).
double unit_draw(std::uint64_t seed, std::size_t case_index, std::size_t axis);

}  // namespace tecs::sweep
