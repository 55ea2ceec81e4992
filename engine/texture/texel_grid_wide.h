#pragma once
// TexelGrid's and TexelPyramid's 16-lane reads in vector registers (texel_grid.h), in
// AVX-512 (16 lanes, k-masks) and in AVX2 (two halves of 8 lanes, vector masks): the
// lanes' texels found and gathered at once, with the scalar reads' operations in their
// order (no fused multiply-add), so that every value is the same bits. For wraps that
// need no test per lane: Repeat of a power-of-two size (a mask) and Clamp; `wideReads`
// says whether a grid qualifies. Only where the compiler can target x86-64's vector
// extensions (else wideReads is false).

#include <cstdint>

#include "engine/texture/texel_grid.h"

namespace illum {

// Whether `reads` serve `grid` under these wraps: the wraps need no test per lane and
// this CPU runs them (never for WideReads::None).
bool wideReads(const TexelGrid& grid, TextureWrap wrapS, TextureWrap wrapT,
               WideReads reads);

// TexelGrid::closest16 and bilinear16.
void closestAvx512(const TexelGrid& grid, const float* s, const float* t, uint16_t active,
                   TextureWrap wrapS, TextureWrap wrapT, int first, int count,
                   float missing, float* values);
void bilinearAvx512(const TexelGrid& grid, const float* s, const float* t,
                    uint16_t active, TextureWrap wrapS, TextureWrap wrapT, int first,
                    int count, float missing, float* values);
void closestAvx2(const TexelGrid& grid, const float* s, const float* t, uint16_t active,
                 TextureWrap wrapS, TextureWrap wrapT, int first, int count,
                 float missing, float* values);
void bilinearAvx2(const TexelGrid& grid, const float* s, const float* t, uint16_t active,
                  TextureWrap wrapS, TextureWrap wrapT, int first, int count,
                  float missing, float* values);
// Trilinear at 16 lanes (TexelPyramid::trilinear16): each lane's level pair chosen from
// its footprint and the levels' shorter sides (sides[m], m < levels) as trilinearLevels
// chooses it, then each level read for its lanes at once; every level must qualify
// (wideReads).
void trilinearAvx512(const TexelPyramid& pyramid, const float* sides, int levels,
                     const float* s, const float* t, const float* footprint,
                     uint16_t active, TextureWrap wrapS, TextureWrap wrapT, int first,
                     int count, float missing, float* values);
void trilinearAvx2(const TexelPyramid& pyramid, const float* sides, int levels,
                   const float* s, const float* t, const float* footprint,
                   uint16_t active, TextureWrap wrapS, TextureWrap wrapT, int first,
                   int count, float missing, float* values);

}  // namespace illum
