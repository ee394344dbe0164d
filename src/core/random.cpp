#include "soc/core/random.hpp"

#include <cmath>
#include <numbers>

namespace soc {

namespace {
using u128 = pcg_extras::pcg128_t;
u128 join(std::uint64_t hi, std::uint64_t lo) { return (u128(hi) << 64) | u128(lo); }
}  // namespace

std::uint64_t mix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t hash_name(std::string_view name) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t stream_key(std::uint64_t seed, std::string_view experiment, std::string_view agent,
                         std::uint64_t run) noexcept {
  std::uint64_t k = mix64(seed);
  k = mix64(k ^ hash_name(experiment));
  k = mix64(k ^ hash_name(agent));
  return mix64(k ^ run);
}

Rng::Rng(std::uint64_t key) {
  const std::uint64_t w0 = mix64(key);
  const std::uint64_t w1 = mix64(w0);
  const std::uint64_t w2 = mix64(w1);
  const std::uint64_t w3 = mix64(w2);
  engine_ = pcg64(join(w0, w1), join(w2, w3));
}

double Rng::normal() noexcept {
  const double u1 = 1.0 - uniform();  // in (0, 1]: the logarithm is finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace soc
