#pragma once
// TexelGrid's and TexelPyramid's 16-lane reads in AVX-512 (texel_grid.h): the lanes'
// texels found and gathered in vector registers, with the scalar reads' operations in
// their order, so that every value is the same bits. For wraps that need no test per
// lane: Repeat of a power-of-two size (a mask) and Clamp; `wideReads` says whether a
// grid qualifies. Only where the compiler can target AVX-512 (else wideReads is false).

#include <cstdint>

#include "engine/texture/texel_grid.h"

namespace illum {

// Whether the wide reads serve `grid` under these wraps.
bool wideReads(const TexelGrid& grid, TextureWrap wrapS, TextureWrap wrapT);

void closestWide(const TexelGrid& grid, const float* s, const float* t, uint16_t active,
                 TextureWrap wrapS, TextureWrap wrapT, int first, int count,
                 float missing, float* values);
void bilinearWide(const TexelGrid& grid, const float* s, const float* t, uint16_t active,
                  TextureWrap wrapS, TextureWrap wrapT, int first, int count,
                  float missing, float* values);
// Trilinear at 16 lanes (TexelPyramid::trilinear16): each lane's level pair chosen from
// its footprint and the levels' shorter sides (sides[m], m < levels) as trilinearLevels
// chooses it, then each level read for its lanes at once; every level must qualify
// (wideReads).
void trilinearWide(const TexelPyramid& pyramid, const float* sides, int levels,
                   const float* s, const float* t, const float* footprint,
                   uint16_t active, TextureWrap wrapS, TextureWrap wrapT, int first,
                   int count, float missing, float* values);

}  // namespace illum
