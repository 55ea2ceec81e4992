// The settings' names and limits (settings.h): one table per enumeration, one validate()
// for the parser, the command line and the sweep.

#include "engine/scene/settings.h"

#include <gtest/gtest.h>

namespace illum {
namespace {

template <typename Enum>
void expectRoundTrip() {
    for (const auto& [spelling, value] : EnumNames<Enum>::kTable) {
        EXPECT_EQ(name(value), spelling);
        EXPECT_EQ(parseName<Enum>(spelling), value);
    }
    EXPECT_EQ(parseName<Enum>("no such name"), std::nullopt);
    EXPECT_EQ(names<Enum>().size(), EnumNames<Enum>::kTable.size());
}

TEST(SettingsNames, EveryNameParsesBackToItsValue) {
    expectRoundTrip<ShadingMode>();
    expectRoundTrip<SpecularForm>();
    expectRoundTrip<TransparencyModel>();
    expectRoundTrip<BvhLayout>();
    EXPECT_EQ(nameList<ShadingMode>(), "flat, gouraud, fast-phong, phong");
}

std::optional<SettingsField> problemWith(int width, int height, int spp, int maxDepth) {
    CameraSettings camera;
    camera.width = width;
    camera.height = height;
    RenderSettings settings;
    settings.samplesPerPixel = spp;
    settings.maxDepth = maxDepth;
    std::optional<SettingsProblem> problem = validate(camera, settings);
    if (problem) return problem->field;
    return std::nullopt;
}

TEST(SettingsValidate, TheLimitsHoldWhoeverSetsTheValues) {
    EXPECT_EQ(problemWith(640, 480, 1, 8), std::nullopt);
    EXPECT_EQ(problemWith(kMaxImageSide, 4096, kMaxSamplesPerPixel, kMaxDepthLimit),
              std::nullopt);  // 16384 x 4096 = 2^26 pixels, the most
    EXPECT_EQ(problemWith(0, 480, 1, 8), SettingsField::Width);
    EXPECT_EQ(problemWith(kMaxImageSide + 1, 1, 1, 8), SettingsField::Width);
    EXPECT_EQ(problemWith(640, -1, 1, 8), SettingsField::Height);
    // Each side allowed, the two together too many: what --width --height once bypassed.
    EXPECT_EQ(problemWith(kMaxImageSide, kMaxImageSide, 1, 8), SettingsField::Pixels);
    for (int spp : {2, 3, 7, 8, 12, 1023})  // any count, square or not
        EXPECT_EQ(problemWith(640, 480, spp, 8), std::nullopt) << spp;
    EXPECT_EQ(problemWith(640, 480, 0, 8), SettingsField::SamplesPerPixel);
    EXPECT_EQ(problemWith(640, 480, kMaxSamplesPerPixel + 1, 8),
              SettingsField::SamplesPerPixel);
    EXPECT_EQ(problemWith(640, 480, 1, -1), SettingsField::MaxDepth);
    EXPECT_EQ(problemWith(640, 480, 1, kMaxDepthLimit + 1), SettingsField::MaxDepth);
}

TEST(SettingsValidate, SamplesPerPixelOutOfRangeSaysWhatIsExpected) {
    RenderSettings settings;
    settings.samplesPerPixel = 0;
    std::optional<SettingsProblem> problem = validate(CameraSettings{}, settings);
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->message, "expected an integer in 1..1024, got 0");
}

}  // namespace
}  // namespace illum
