// Integer hash finalisers: bijections with good avalanche, used for the sample streams
// (common/render/sampler.h) and for spatial hashing (common/chem/bonds.cpp).
#pragma once
#include <cstdint>
#include <string>

namespace ocular {

// 32-bit finaliser ("lowbias32", C. Wellons): a bijection with good avalanche.
inline uint32_t hash_u32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

// 64-bit finaliser (SplitMix64 / Stafford "Mix13"): a bijection with good avalanche.
inline uint64_t hash_u64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

// FNV-1a 64 over a sequence of strings: start from kFnv1aBasis and add each string; a
// separator byte after each, so that ("ab", "c") and ("a", "bc") differ. For content
// keys (cached references, the scene hash in an image's metadata), not for security.
constexpr uint64_t kFnv1aBasis = 14695981039346656037ull;
inline void fnv1a(uint64_t& h, const std::string& bytes) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  h ^= 0xff;
  h *= 1099511628211ull;
}

}  // namespace ocular
