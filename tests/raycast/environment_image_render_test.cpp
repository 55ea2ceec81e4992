// Environment images in the ray-cast path, read through the texture plugin: rays that
// miss see the image along them, a floor under it reflects k_d times its cosine-weighted
// average, the same bytes at any thread count, and the scene file's errors.

#include <gtest/gtest.h>

#include <string>

#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "engine/texture/texture_lookup.h"
#include "tests/test_support.h"

namespace illum {
namespace {

// 64 x 32, linear: above the horizon warm on the left half (s < 1/2) and cool on the
// right; black below.
const Color kWarm(1.0f, 0.5f, 0.25f), kCool(0.25f, 0.5f, 1.0f);
std::string skyImage() {
    static const std::string path = [] {
        Image image(64, 32);
        for (int y = 0; y < 16; ++y)  // the top rows: t above 1/2
            for (int x = 0; x < 64; ++x) image.at(x, y) = x < 32 ? kWarm : kCool;
        std::string out = testing::freshOutputPath("environment-sky.exr");
        writeImage(out, image, {});
        return out;
    }();
    return path;
}

// A floor of k_d 0.8 under the image at intensity 2, seen from `eye` towards `lookAt`.
Scene underTheImage(const std::string& eye, const std::string& lookAt,
                    const std::string& extra = "") {
    return parseSceneText(R"({
        "camera": {"eye": )" + eye +
                              R"(, "lookAt": )" + lookAt +
                              R"(, "fovY": 10, "width": 17, "height": 17},
        "lights": [{"type": "environment", "samples": 1024, "resolution": 64,
                    "intensity": {"texture": ")" +
                              skyImage() + R"(", "factor": 2})" + extra + R"(}],
        "materials": {"matte": {"ambient": 0, "diffuse": 0.8, "specular": 0}},
        "objects": [{"type": "quad", "size": [2000, 2000], "material": "matte"}]})",
                          "image-sky.json");
}

Image render(const Scene& scene, int threads = 0) {
    std::unique_ptr<TextureLookup> textures =
        openTextures(scene, SceneFiles(), textureOptions(scene.settings));
    RenderOptions options;
    options.textures = textures.get();
    options.threads = threads;
    return renderRaycast(scene, options).image;
}

TEST(EnvironmentImageRender, RaysThatMissSeeTheImage) {
    // Along +z, s = 3/4: the cool half; along -z, s = 1/4: the warm one (Cycles'
    // mapping).
    Image cool = render(underTheImage("[0, 1, 0]", "[0, 1.3, 1]"));
    Image warm = render(underTheImage("[0, 1, 0]", "[0, 1.3, -1]"));
    EXPECT_LT(glm::distance(cool.at(8, 8), 2.0f * kCool), 1e-4f);
    EXPECT_LT(glm::distance(warm.at(8, 8), 2.0f * kWarm), 1e-4f);
}

TEST(EnvironmentImageRender, AFloorReflectsKdTimesTheSkysAverage) {
    // Facing up, the cosine weight depends on the height alone: each channel gets the
    // mean of the two halves, times the factor 2 and k_d 0.8.
    Image floor = render(underTheImage("[0, 5, 0.001]", "[0, 0, 0]"));
    Color expected = 0.8f * 2.0f * 0.5f * (kWarm + kCool);
    Color seen = floor.at(8, 8);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(seen[c], expected[c], 0.01f * expected[c]) << c;
}

TEST(EnvironmentImageRender, TheSameBytesAtAnyThreadCount) {
    Scene scene = underTheImage("[0, 3, 4]", "[0, 0, 0]");
    EXPECT_TRUE(testing::sameBytes(render(scene, 1), render(scene, 2)));
}

TEST(EnvironmentImageRender, WithoutTheLookupTheRenderSaysWhy) {
    Scene scene = underTheImage("[0, 3, 4]", "[0, 0, 0]");
    EXPECT_THROW(renderRaycast(scene), Error);
}

TEST(EnvironmentImageRender, BadValuesNameTheirKey) {
    auto expectError = [](const std::string& light, const std::string& key) {
        try {
            parseSceneText(
                R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]}, "lights": [)" +
                    light + "]}",
                "bad.json");
            ADD_FAILURE() << "no error for " << light;
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
    };
    expectError(R"({"type": "environment", "intensity": {"texture": "no-such.exr"}})",
                "lights[0].intensity.texture");
    expectError(R"({"type": "environment", "intensity": 1, "resolution": 64})",
                "lights[0].resolution");
    expectError(R"({"type": "environment", "intensity": {"texture": ")" + skyImage() +
                    R"("}, "resolution": 8})",
                "lights[0].resolution");
}

}  // namespace
}  // namespace illum
