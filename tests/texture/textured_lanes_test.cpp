// A packet's textured lanes (texturedLanes, the ray-cast path's primary hits) give each
// lane the terms and shading normal that one point's texturedTerms and mappedNormal give
// it, bit for bit: for MTL-style maps with normal and bump maps, and for glTF's
// metallic-roughness model with occlusion and BLEND coverage, over several UV sets.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/scene/scene.h"
#include "engine/texture/surface_terms.h"
#include "engine/texture/texture_lookup.h"

namespace illum {
namespace {

// Texels that vary with (s, t), the footprint and the image: a smooth function in
// [0.05, 0.95], so that every term, n_s and the normal change from lane to lane.
class PatternLookup final : public TextureLookup {
  public:
    void lookup(const TextureBinding& binding, const TextureQuery& q, int channels,
                float* values) const override {
        for (int k = 0; k < channels; ++k) {
            const float phase = float(binding.image) + 0.7f * float(binding.channel + k);
            values[k] = 0.5f + 0.45f * std::sin(6.1f * q.s + 4.3f * q.t + phase +
                                                20.0f * (q.dsdx + q.dtdy));
        }
    }
};

TextureBinding bindingOf(uint32_t image, uint32_t uvSet, Color factor) {
    TextureBinding binding;
    binding.image = image;
    binding.uvSet = uvSet;
    binding.factor = factor;
    binding.uvTransform =
        Mat3(Vec3(1.5f, 0.2f, 0), Vec3(-0.1f, 2.0f, 0), Vec3(0.3f, -0.4f, 1));
    return binding;
}

// Random coordinates, footprints and tangent frames in every set.
SurfaceUv randomUv(std::mt19937& random) {
    std::uniform_real_distribution<float> coordinate(-2.0f, 3.0f), change(-0.05f, 0.05f),
        axis(-1.0f, 1.0f);
    SurfaceUv uv;
    for (int k = 0; k < kMaxUvSets; ++k) {
        uv.uv[k] = Vec2(coordinate(random), coordinate(random));
        uv.perPixelX[k] = Vec2(change(random), change(random));
        uv.perPixelY[k] = Vec2(change(random), change(random));
        uv.dPdu[k] = Vec3(1.0f + axis(random), 0.3f * axis(random), 0.2f * axis(random));
        uv.dPdv[k] = Vec3(0.3f * axis(random), 1.0f + axis(random), 0.2f * axis(random));
    }
    return uv;
}

void expectLanesMatchPoints(const Scene& scene, uint16_t lanes) {
    const Material& material = scene.materials[0];
    const MaterialTextures& textures = scene.materialTextures[0];
    PatternLookup lookup;
    std::mt19937 random(31);
    std::uniform_real_distribution<float> axis(-1.0f, 1.0f);
    SurfaceUv points[16];
    Vec3 normals[16];
    SurfaceUvLanes uv;
    uv.clear(kMaxUvSets);
    alignas(64) float normalX[16], normalY[16], normalZ[16];
    for (int lane = 0; lane < 16; ++lane) {
        points[lane] = randomUv(random);
        normals[lane] =
            glm::normalize(Vec3(0.3f * axis(random), 0.3f * axis(random), 1.0f));
        uv.set(lane, points[lane]);
        normalX[lane] = normals[lane].x;
        normalY[lane] = normals[lane].y;
        normalZ[lane] = normals[lane].z;
    }
    const std::vector<LaneTexturePlan> plans =
        laneTexturePlans(scene, &lookup, TextureFilter::Trilinear);
    ASSERT_EQ(plans.size(), 1u);
    ASSERT_TRUE(plans[0].shades);
    TermsAt<16> terms;
    texturedLanes(material, textures, plans[0].reads, lookup, uv, lanes, terms, normalX,
                  normalY, normalZ);
    for (int lane = 0; lane < 16; ++lane) {
        SCOPED_TRACE("lane " + std::to_string(lane));
        if (!(lanes >> lane & 1)) {  // left as it was
            EXPECT_EQ(normalX[lane], normals[lane].x);
            continue;
        }
        const SurfaceTerms point =
            texturedTerms(material, textures, lookup, points[lane]);
        auto colour = [&](const float(&term)[3][16]) {
            return Color(term[0][lane], term[1][lane], term[2][lane]);
        };
        EXPECT_EQ(colour(terms.ambient), point.ambient);
        EXPECT_EQ(colour(terms.diffuse), point.diffuse);
        EXPECT_EQ(colour(terms.specular), point.specular);
        EXPECT_EQ(colour(terms.emission), point.emission);
        EXPECT_EQ(terms.shininess[lane], point.shininess);
        EXPECT_EQ(terms.transparency[lane], point.transparency);
        const Vec3 normal =
            mappedNormal(material, scene, &lookup, points[lane], normals[lane]);
        EXPECT_EQ(Vec3(normalX[lane], normalY[lane], normalZ[lane]), normal);
        EXPECT_NE(normal, normals[lane]);  // the maps did turn it
    }
}

TEST(TexturedLanes, MtlMapsMatchEachPoint) {
    Scene scene;
    Material material;
    material.textures = 0;
    material.transparency = 0.2f;
    scene.materials = {material};
    MaterialTextures textures;
    textures.ambient = bindingOf(0, 0, Color(0.5f));
    textures.diffuse = bindingOf(0, 0, Color(0.9f, 0.8f, 0.7f));  // shares ambient's read
    textures.specular = bindingOf(1, 1, Color(0.6f));
    textures.shininess = bindingOf(2, 0, Color(80.0f));
    textures.emission = bindingOf(3, 2, Color(0.1f, 0.2f, 0.3f));
    textures.transparency = bindingOf(4, 3, Color(0.7f));
    textures.normal = bindingOf(5, 1, Color(1.0f));
    textures.normalScale = 0.8f;
    textures.bump = bindingOf(6, 2, Color(1.0f));
    textures.bumpMultiplier = 0.3f;
    scene.materialTextures = {textures};
    expectLanesMatchPoints(scene, 0xffff);
    expectLanesMatchPoints(scene, 0x5a3c);
}

TEST(TexturedLanes, GltfModelMatchesEachPoint) {
    Scene scene;
    Material material;
    material.textures = 0;
    scene.materials = {material};
    MaterialTextures textures;
    textures.baseColor = bindingOf(0, 0, Color(1.0f));
    textures.baseColorFactor = Color(0.9f, 0.7f, 0.5f);
    textures.metallicRoughness = bindingOf(1, 1, Color(1.0f));
    textures.metallicRoughness->channel = 1;
    textures.occlusion = bindingOf(2, 0, Color(1.0f));
    textures.occlusionStrength = 0.6f;
    textures.coverage = bindingOf(3, 0, Color(1.0f));
    textures.coverage->channel = 3;
    textures.blend = true;
    textures.normal = bindingOf(4, 0, Color(1.0f));
    scene.materialTextures = {textures};
    expectLanesMatchPoints(scene, 0xffff);
    expectLanesMatchPoints(scene, 0x0181);
}

}  // namespace
}  // namespace illum
