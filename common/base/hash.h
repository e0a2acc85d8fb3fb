// Integer hash finalisers: bijections with good avalanche, used for the sample streams
// (common/render/sampler.h) and for spatial hashing (common/chem/bonds.cpp).
#pragma once
#include <cstdint>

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

}  // namespace ocular
