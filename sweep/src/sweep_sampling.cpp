#include "tecs/sweep/sweep_sampling.hpp"

namespace tecs::sweep {

namespace {
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace

double unit_draw(std::uint64_t seed, std::size_t case_index, std::size_t axis) {
  const std::uint64_t h = mix(mix(mix(seed) ^ static_cast<std::uint64_t>(case_index)) ^ static_cast<std::uint64_t>(axis));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace tecs::sweep
