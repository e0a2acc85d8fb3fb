// Deterministic sample streams: every random number is a pure function of
// (seed, pixel, sample index, dimension), so a render is bit-identical with any
// number of threads and any tile order.
//
// 2D: the Sobol (0,2)-sequence (van der Corput x Pascal-matrix dimension), Owen-scrambled
// with an independent hash-based nested-uniform scramble per (seed, pixel, dim_pair) and
// per coordinate, and with the sample index itself shuffled by a nested-uniform
// permutation so that different dimension pairs are decorrelated (Burley 2020,
// "Practical Hash-based Owen Scrambling", JCGT 9(4)). The index shuffle maps every
// aligned block of 2^k indices onto an aligned block of 2^k indices, so the first 2^k
// samples of a pair (and every later aligned block) form a (0,k,2)-net: each of the 2^k
// elementary intervals of every shape holds exactly one point.
// 1D: the same construction on the van der Corput sequence alone (stratified in 1D).
//
// Kept free of std containers and of anything a C compiler could not mirror, so that the
// same streams can be written in OpenCL C later (the GPU path must share the *convention*,
// i.e. these exact integer operations, not this file).
#pragma once
#include <cstdint>

#include "common/base/hash.h"

namespace ocular {

struct Sample2 {
  double u, v;  // each in [0, 1)
};

// Exact conversion of 32 random bits to [0, 1): the largest value is 1 - 2^-32 (exact in
// double). A float mirror must use (x >> 8) * 2^-24 instead, since float(x) rounds up.
inline double u32_to_unit(uint32_t x) { return double(x) * 0x1p-32; }

inline uint32_t reverse_bits_u32(uint32_t x) {
  x = ((x >> 1) & 0x55555555U) | ((x & 0x55555555U) << 1);
  x = ((x >> 2) & 0x33333333U) | ((x & 0x33333333U) << 2);
  x = ((x >> 4) & 0x0f0f0f0fU) | ((x & 0x0f0f0f0fU) << 4);
  x = ((x >> 8) & 0x00ff00ffU) | ((x & 0x00ff00ffU) << 8);
  return (x >> 16) | (x << 16);
}

// Laine-Karras-style permutation in the bit-reversed domain (Burley 2020, with the
// improved constants of N. Vegdahl 2021). Every step is either an addition, a
// multiplication by an odd number, or x ^= x * even; each of them changes bit i only as a
// function of bits < i, which is exactly the structure of a nested-uniform (Owen) scramble.
inline uint32_t laine_karras_permutation(uint32_t x, uint32_t seed) {
  x ^= x * 0x3d20adeaU;
  x += seed;
  x *= (seed >> 16) | 1U;
  x ^= x * 0x05526c56U;
  x ^= x * 0x53a22864U;
  return x;
}

// Owen scramble of a 0.32 fixed-point value: bit j (counted from the most significant)
// is flipped as a hash of the seed and the bits above it.
inline uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed) {
  return reverse_bits_u32(laine_karras_permutation(reverse_bits_u32(x), seed));
}

// Sobol dimension 0 (van der Corput in base 2) as 0.32 fixed point.
inline uint32_t sobol_dim0(uint32_t index) { return reverse_bits_u32(index); }

// Sobol dimension 1: generator matrix = Pascal's triangle mod 2 (direction numbers of the
// primitive polynomial x + 1). With dimension 0 it is a (0,2)-sequence. The matrix is
// linear over GF(2), so it is applied a byte at a time from four 256-entry tables.
inline uint32_t sobol_dim1_bitwise(uint32_t index) {
  uint32_t r = 0;
  for (uint32_t v = 0x80000000U; index != 0; index >>= 1, v ^= v >> 1) {
    if (index & 1U) r ^= v;
  }
  return r;
}

struct SobolDim1Tables {
  uint32_t t[4][256];
  constexpr SobolDim1Tables() : t{} {
    for (uint32_t k = 0; k < 4; ++k)
      for (uint32_t b = 0; b < 256; ++b) {
        uint32_t index = b << (8 * k), r = 0;
        for (uint32_t v = 0x80000000U; index != 0; index >>= 1, v ^= v >> 1)
          if (index & 1U) r ^= v;
        t[k][b] = r;
      }
  }
};
inline constexpr SobolDim1Tables kSobolDim1Tables{};

inline uint32_t sobol_dim1(uint32_t index) {
  const auto& T = kSobolDim1Tables.t;
  return T[0][index & 0xffU] ^ T[1][(index >> 8) & 0xffU] ^ T[2][(index >> 16) & 0xffU] ^ T[3][index >> 24];
}

// One 64-bit key per (seed, pixel, domain). Each step is a bijection of its input, so for a
// fixed seed distinct pixels give distinct keys, and likewise for domains.
inline uint64_t sample_stream_key(uint64_t seed, uint64_t pixel, uint64_t domain) {
  uint64_t h = hash_u64(seed + 0x9e3779b97f4a7c15ULL);
  h = hash_u64(h ^ pixel);
  h = hash_u64(h ^ (domain + 0x632be59bd9b4e019ULL));
  return h;
}

// Domains: dimension pairs take even numbers, 1D dimensions odd ones, so the 1D and 2D
// streams never share a scramble.
inline uint64_t sample_domain_2d(uint32_t dim_pair) { return 2ULL * dim_pair; }
inline uint64_t sample_domain_1d(uint32_t dim) { return 2ULL * dim + 1ULL; }

// The 2D stream of one (seed, pixel, dim_pair): its scramble seeds computed once, so a
// loop over samples pays only for the per-sample permutation.
struct SampleStream2D {
  uint32_t shuffle_seed, x_seed, y_seed;
  SampleStream2D(uint64_t seed, uint64_t pixel, uint32_t dim_pair) {
    const uint64_t key = sample_stream_key(seed, pixel, sample_domain_2d(dim_pair));
    const uint64_t key2 = hash_u64(key ^ 0xd1b54a32d192ed03ULL);
    shuffle_seed = uint32_t(key);
    x_seed = uint32_t(key >> 32);
    y_seed = uint32_t(key2);
  }
  Sample2 operator()(uint32_t sample_index) const {
    const uint32_t index = nested_uniform_scramble(sample_index, shuffle_seed);
    const uint32_t x = nested_uniform_scramble(sobol_dim0(index), x_seed);
    const uint32_t y = nested_uniform_scramble(sobol_dim1(index), y_seed);
    return Sample2{u32_to_unit(x), u32_to_unit(y)};
  }
};

inline Sample2 sample_2d(uint64_t seed, uint64_t pixel, uint32_t sample_index, uint32_t dim_pair) {
  return SampleStream2D(seed, pixel, dim_pair)(sample_index);
}

inline double sample_1d(uint64_t seed, uint64_t pixel, uint32_t sample_index, uint32_t dim) {
  const uint64_t key = sample_stream_key(seed, pixel, sample_domain_1d(dim));
  const uint32_t index = nested_uniform_scramble(sample_index, uint32_t(key));
  return u32_to_unit(nested_uniform_scramble(sobol_dim0(index), uint32_t(key >> 32)));
}

}  // namespace ocular
