// Textures through `illum export` (issue 31): a textured OBJ+MTL and a textured glTF
// written as .gltf (images as data URIs) and .glb (images in the binary chunk), read back
// with the same bindings and rendered (ray cast, through the texture plugin) to the same
// pixels; the glTF slots alone, as another reader sees them, give the glTF's own
// bindings; a map with no glTF slot is kept in extras.illum and warned of.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/image/image_io.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/gltf_export.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/scene_file.h"
#include "engine/texture/texture_lookup.h"
#include "tests/test_support.h"

namespace illum {
namespace {

using Json = nlohmann::json;

// An image of known, varied texels, by illum's own PNG writer.
void writeTestImage(const std::string& path, int side, Vec3 seed) {
    Image image(side, side);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x)
            image.at(x, y) =
                glm::fract(seed * Vec3(float(x + 1), float(y + 2), float(x + y + 3)));
    writeImage(path, image, WriteOptions{});
}

std::string fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The encoded bytes of scene image i, from its model or its file.
std::string imageBytes(const Scene& scene, uint32_t i) {
    const TextureImage& image = scene.textures.at(i);
    if (image.bytes) return std::string(image.bytes->begin(), image.bytes->end());
    return fileBytes(image.path);
}

const std::vector<
    std::pair<const char*, std::optional<TextureBinding> MaterialTextures::*>>
    kSlots = {{"ambient", &MaterialTextures::ambient},
              {"diffuse", &MaterialTextures::diffuse},
              {"specular", &MaterialTextures::specular},
              {"shininess", &MaterialTextures::shininess},
              {"emission", &MaterialTextures::emission},
              {"transparency", &MaterialTextures::transparency},
              {"occlusion", &MaterialTextures::occlusion},
              {"baseColor", &MaterialTextures::baseColor},
              {"metallicRoughness", &MaterialTextures::metallicRoughness},
              {"coverage", &MaterialTextures::coverage},
              {"normal", &MaterialTextures::normal},
              {"bump", &MaterialTextures::bump}};

// Two bindings alike: the same image (its bytes and colour space; the scenes number
// their images each its own way) read alike. `transformTolerance` 0: the same bits.
void expectSameBinding(const Scene& a, const TextureBinding& x, const Scene& b,
                       const TextureBinding& y, float transformTolerance) {
    EXPECT_EQ(imageBytes(a, x.image), imageBytes(b, y.image));
    EXPECT_EQ(a.textures[x.image].colorSpace, b.textures[y.image].colorSpace);
    EXPECT_EQ(x.uvSet, y.uvSet);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            EXPECT_NEAR(x.uvTransform[c][r], y.uvTransform[c][r], transformTolerance)
                << "uvTransform[" << c << "][" << r << "]";
    EXPECT_EQ(x.wrapS, y.wrapS);
    EXPECT_EQ(x.wrapT, y.wrapT);
    EXPECT_EQ(x.factor, y.factor);
    EXPECT_EQ(x.channel, y.channel);
    EXPECT_EQ(x.filter, y.filter);
}

// The textured material of `b` that is `a`'s (its name ends in a's).
const Material& counterpart(const Scene& b, const Material& m) {
    for (const Material& candidate : b.materials) {
        if (candidate.name.size() >= m.name.size() &&
            candidate.name.compare(candidate.name.size() - m.name.size(), m.name.size(),
                                   m.name) == 0)
            return candidate;
    }
    ADD_FAILURE() << "no material " << m.name << " read back";
    return b.materials.at(0);
}

// Every textured material of `a` has in `b` the same bindings (`allSlots`: and the
// same strengths and model constants).
void expectSameTextures(const Scene& a, const Scene& b, bool allSlots,
                        float transformTolerance) {
    int textured = 0;
    for (const Material& m : a.materials) {
        if (!m.textured()) continue;
        ++textured;
        SCOPED_TRACE(m.name);
        const Material& n = counterpart(b, m);
        ASSERT_TRUE(n.textured());
        const MaterialTextures& x = a.materialTextures[m.textures];
        const MaterialTextures& y = b.materialTextures[n.textures];
        for (const auto& [name, slot] : kSlots) {
            SCOPED_TRACE(name);
            ASSERT_EQ(bool(x.*slot), bool(y.*slot));
            if (x.*slot)
                expectSameBinding(a, *(x.*slot), b, *(y.*slot), transformTolerance);
        }
        EXPECT_EQ(x.occlusionStrength, y.occlusionStrength);
        EXPECT_EQ(x.normalScale, y.normalScale);
        EXPECT_EQ(x.alphaCutoff, y.alphaCutoff);
        EXPECT_EQ(x.blend, y.blend);
        if (!allSlots) continue;
        EXPECT_EQ(x.bumpMultiplier, y.bumpMultiplier);
        EXPECT_EQ(x.baseColorFactor, y.baseColorFactor);
        EXPECT_EQ(x.metallicFactor, y.metallicFactor);
        EXPECT_EQ(x.roughnessFactor, y.roughnessFactor);
        EXPECT_EQ(x.ior, y.ior);
        EXPECT_EQ(x.specularWeight, y.specularWeight);
        EXPECT_EQ(x.specularColor, y.specularColor);
    }
    EXPECT_GT(textured, 0);
}

Image renderThroughPlugin(const Scene& scene) {
    std::unique_ptr<TextureLookup> lookup =
        openTextures(scene, SceneFiles(), textureOptions(scene.settings));
    EXPECT_TRUE(lookup);
    RenderOptions options;
    options.textures = lookup.get();
    return renderRaycast(scene, options).image;
}

// How many pixels differ at all, and whether the image is not one colour (the textures
// show).
int differingPixels(const Image& a, const Image& b) {
    EXPECT_EQ(a.width(), b.width());
    EXPECT_EQ(a.height(), b.height());
    int differing = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) differing += a.at(x, y) != b.at(x, y);
    return differing;
}

int distinctColours(const Image& image) {
    std::vector<Color> seen;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (std::find(seen.begin(), seen.end(), image.at(x, y)) == seen.end() &&
                seen.size() < 1000)
                seen.push_back(image.at(x, y));
    return int(seen.size());
}

struct Exported {
    Scene scene;
    GltfExport file;
    std::string path;
};

Exported exportAndRead(const Scene& scene, const std::string& name) {
    Exported result;
    result.file = exportGltf(
        scene, name.ends_with(".glb") ? GltfContainer::Binary : GltfContainer::Text);
    result.path = testing::freshOutputPath(name);
    std::ofstream(result.path, std::ios::binary) << result.file.bytes;
    result.scene = parseGltfScene(result.path);
    return result;
}

// The .gltf's JSON, or the .glb's JSON chunk.
Json gltfJson(const std::string& bytes) {
    if (bytes.compare(0, 4, "glTF") != 0) return Json::parse(bytes);
    uint32_t length = 0;
    for (int i = 0; i < 4; ++i) length |= uint32_t(uint8_t(bytes[12 + i])) << (8 * i);
    return Json::parse(bytes.substr(20, length));
}

// Renders `scene` and its export read back, as .gltf and as .glb, alike to the bit.
void expectSameRenders(const Scene& scene, const std::string& name) {
    const Image original = renderThroughPlugin(scene);
    EXPECT_GT(distinctColours(original), 20) << "the textures should show";
    for (const char* extension : {".gltf", ".glb"}) {
        SCOPED_TRACE(extension);
        Exported back = exportAndRead(scene, name + extension);
        // Every image is inside the file: the folder of the sources plays no part.
        for (const TextureImage& image : back.scene.textures) EXPECT_TRUE(image.bytes);
        Json json = gltfJson(back.file.bytes);
        ASSERT_TRUE(json.contains("images"));
        for (const Json& image : json["images"]) {
            if (std::string(extension) == ".glb") {
                EXPECT_TRUE(image.contains("bufferView"));
                EXPECT_EQ(image["mimeType"], "image/png");
            } else {
                EXPECT_EQ(
                    image["uri"].get<std::string>().rfind("data:image/png;base64,", 0),
                    0u);
            }
        }
        expectSameTextures(scene, back.scene, true, 0.0f);
        EXPECT_EQ(differingPixels(original, renderThroughPlugin(back.scene)), 0);
    }
}

// A head-on square (two triangles) of exact texture coordinates in `folder`, with its
// MTL material: k_d, I_emiss and a normal map from images, and k_s from an image glTF
// has no slot for.
Scene texturedObjScene(const std::string& folder) {
    std::filesystem::create_directories(folder);
    writeTestImage(folder + "kd.png", 8, Vec3(0.37f, 0.61f, 0.23f));
    writeTestImage(folder + "ke.png", 4, Vec3(0.13f, 0.29f, 0.71f));
    writeTestImage(folder + "normal.png", 8, Vec3(0.11f, 0.17f, 0.05f));
    writeTestImage(folder + "ks.png", 4, Vec3(0.53f, 0.41f, 0.67f));
    std::ofstream(folder + "square.mtl")
        << "newmtl painted\nKa 0.1 0.1 0.1\nKd 0.9 0.8 0.7\n"
           "Ks 0.5 0.5 0.5\nNs 40\nKe 0.3 0.2 0.1\n"
           "map_Kd -s 2 2 1 kd.png\nmap_Ke ke.png\n"
           "norm normal.png\nmap_Ks ks.png\n";
    std::ofstream(folder + "square.obj")
        << "mtllib square.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
           "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
           "usemtl painted\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
    std::ofstream(folder + "scene.json") << R"({
        "camera": {"eye": [0, 0, 3], "lookAt": [0, 0, 0], "up": [0, 1, 0], "fovY": 50,
                   "width": 48, "height": 48},
        "render": {"textureFilter": "bilinear"},
        "lights": [{"type": "point", "position": [0.5, 0.7, 2], "intensity": 1.5}],
        "objects": [{"type": "mesh", "file": "square.obj"}]})";
    return parseSceneFile(folder + "scene.json");
}

TEST(GltfTextureExport, ObjMtlMapsRenderTheSameBytes) {
    Scene scene = texturedObjScene(testing::outputPath("texture-export-obj") + "/");
    ASSERT_EQ(scene.textures.size(), 4u);
    expectSameRenders(scene, "texture-export-obj");
}

// k_d's map goes to baseColorTexture (with -s as KHR_texture_transform), map_Ke to
// emissiveTexture, norm to normalTexture; map_Ks has no glTF slot: it round-trips
// through extras.illum (ObjMtlMapsRenderTheSameBytes) and is warned of by name.
TEST(GltfTextureExport, ObjMapsInTheirGltfSlotsAndMapKsWarned) {
    Scene scene = texturedObjScene(testing::outputPath("texture-export-slots") + "/");
    GltfExport exported = exportGltf(scene);
    const Json json = gltfJson(exported.bytes);
    Json material;
    for (const Json& m : json["materials"])
        if (m["name"].get<std::string>().ends_with("painted")) material = m;
    ASSERT_FALSE(material.is_null());
    const Json& base = material["pbrMetallicRoughness"]["baseColorTexture"];
    ASSERT_TRUE(base.is_object());
    EXPECT_EQ(base["extensions"]["KHR_texture_transform"]["scale"], Json({2.0, 2.0}));
    EXPECT_EQ(material["pbrMetallicRoughness"]["baseColorFactor"],
              Json({0.9f, 0.8f, 0.7f, 1.0f}));
    EXPECT_TRUE(material.contains("emissiveTexture"));
    EXPECT_TRUE(material.contains("normalTexture"));
    EXPECT_TRUE(material["extras"]["illum"]["textures"].contains("specular"));
    EXPECT_NE(json["extensionsUsed"].dump().find("KHR_texture_transform"),
              std::string::npos);
    ASSERT_EQ(exported.warnings.size(), 1u);
    EXPECT_NE(exported.warnings[0].find("painted"), std::string::npos)
        << exported.warnings[0];
    EXPECT_NE(exported.warnings[0].find("map_Ks"), std::string::npos)
        << exported.warnings[0];
    EXPECT_NE(exported.warnings[0].find("extras.illum"), std::string::npos);
}

// A glTF square in `folder`, its images files beside it: base colour through a NEAREST
// sampler and a KHR_texture_transform, metallic-roughness, normal (scale 0.7), emissive
// on TEXCOORD_1, occlusion (strength 0.6), alpha MASK; or, `blendAndTransmission`, alpha
// BLEND and KHR_materials_transmission's texture.
std::string writeTexturedGltf(const std::string& folder,
                              bool blendAndTransmission = false) {
    std::filesystem::create_directories(folder);
    const char* images[] = {"base.png", "mr.png", "normal.png", "emissive.png",
                            "occlusion.png"};
    for (int i = 0; i < 5; ++i)
        writeTestImage(folder + images[i], 4 + 2 * i,
                       Vec3(0.31f + 0.1f * i, 0.57f, 0.19f));
    // Positions, normals, two UV sets (glTF's v down the image), indices.
    std::vector<float> floats = {
        -1,   -1,   0,    1,    -1,   0,    1,    1,   0, -1, 1, 0,  // POSITION
        0,    0,    1,    0,    0,    1,    0,    0,   1, 0,  0, 1,  // NORMAL
        0,    1,    1,    1,    1,    0,    0,    0,                 // TEXCOORD_0
        0.25, 0.75, 0.75, 0.75, 0.75, 0.25, 0.25, 0.25};
    std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
    std::string bin(reinterpret_cast<const char*>(floats.data()), floats.size() * 4);
    bin.append(reinterpret_cast<const char*>(indices.data()), indices.size() * 4);
    std::ofstream(folder + "square.bin", std::ios::binary) << bin;
    auto view = [](size_t offset, size_t length) {
        return Json{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
    };
    auto accessor = [](int v, int count, const char* type, int component) {
        return Json{{"bufferView", v},
                    {"count", count},
                    {"type", type},
                    {"componentType", component}};
    };
    Json gltf = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"KHR_texture_transform", "KHR_lights_punctual"}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0, 1, 2}}}}},
        {"nodes",
         {{{"mesh", 0}},
          {{"camera", 0}, {"translation", {0, 0, 3}}},
          {{"translation", {0.5, 0.7, 2}},
           {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}}}},
        {"cameras",
         {{{"type", "perspective"},
           {"perspective", {{"yfov", 0.9}, {"aspectRatio", 1.0}, {"znear", 0.01}}},
           {"extras", {{"illum", {{"width", 48}, {"height", 48}}}}}}}},
        {"extensions",
         {{"KHR_lights_punctual",
           {{"lights", {{{"type", "point"}, {"intensity", 4000.0}}}}}}}},
        {"buffers", {{{"uri", "square.bin"}, {"byteLength", bin.size()}}}},
        {"bufferViews",
         {view(0, 48), view(48, 48), view(96, 32), view(128, 32), view(160, 24)}},
        {"accessors",
         {accessor(0, 4, "VEC3", 5126), accessor(1, 4, "VEC3", 5126),
          accessor(2, 4, "VEC2", 5126), accessor(3, 4, "VEC2", 5126),
          accessor(4, 6, "SCALAR", 5125)}},
        {"meshes",
         {{{"primitives",
            {{{"attributes",
               {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}, {"TEXCOORD_1", 3}}},
              {"indices", 4},
              {"material", 0}}}}}}},
        {"samplers",
         {{{"magFilter", 9728}, {"wrapS", 10497}, {"wrapT", 33648}},
          {{"wrapS", 33071}, {"wrapT", 10497}}}},
        {"images", Json::array()},
        {"textures",
         {{{"source", 0}, {"sampler", 0}},
          {{"source", 1}, {"sampler", 1}},
          {{"source", 2}},
          {{"source", 3}, {"sampler", 1}},
          {{"source", 4}}}},
        {"materials",
         {{{"name", "tiles"},
           {"alphaMode", "MASK"},
           {"alphaCutoff", 0.25},
           {"pbrMetallicRoughness",
            {{"baseColorTexture",
              {{"index", 0},
               {"extensions",
                {{"KHR_texture_transform",
                  {{"offset", {0.25, -0.5}},
                   {"scale", {2.0, 3.0}},
                   {"rotation", 0.3}}}}}}},
             {"baseColorFactor", {0.9, 0.8, 0.6, 0.75}},
             {"metallicRoughnessTexture", {{"index", 1}}},
             {"metallicFactor", 0.5},
             {"roughnessFactor", 0.8}}},
           {"normalTexture", {{"index", 2}, {"scale", 0.7}}},
           {"emissiveTexture", {{"index", 3}, {"texCoord", 1}}},
           {"emissiveFactor", {0.5, 0.4, 0.3}},
           {"occlusionTexture", {{"index", 4}, {"strength", 0.6}}}}}}};
    for (const char* image : images) gltf["images"].push_back({{"uri", image}});
    if (blendAndTransmission) {
        Json& material = gltf["materials"][0];
        material["alphaMode"] = "BLEND";
        material.erase("alphaCutoff");
        material["extensions"]["KHR_materials_transmission"] = {
            {"transmissionFactor", 0.6}, {"transmissionTexture", {{"index", 1}}}};
        gltf["extensionsUsed"].push_back("KHR_materials_transmission");
    }
    std::ofstream(folder + "square.gltf") << gltf.dump(1);
    return folder + "square.gltf";
}

TEST(GltfTextureExport, GltfTexturesRenderTheSameBytes) {
    for (bool blend : {false, true}) {
        SCOPED_TRACE(blend ? "BLEND and transmission" : "MASK");
        const std::string name =
            std::string("texture-export-gltf") + (blend ? "-blend" : "");
        Scene scene =
            parseGltfScene(writeTexturedGltf(testing::outputPath(name) + "/", blend));
        ASSERT_EQ(scene.textures.size(), 5u);
        ASSERT_EQ(scene.materialTextures.size(), 1u);
        const MaterialTextures& t = scene.materialTextures[0];
        ASSERT_TRUE(t.baseColor && t.metallicRoughness && t.normal && t.emission &&
                    t.occlusion && t.coverage);
        ASSERT_EQ(t.baseColor->filter, TextureFilter::Closest);
        ASSERT_EQ(t.emission->uvSet, 1u);
        ASSERT_EQ(t.blend, blend);
        ASSERT_EQ(bool(t.transparency), blend);
        scene.settings.textureFilter = TextureFilter::Bilinear;
        expectSameRenders(scene, name);
        EXPECT_TRUE(exportGltf(scene).warnings.empty());
    }
}

// `glb` with its JSON chunk replaced by `json`, its binary chunk kept.
std::string withJson(const std::string& glb, const Json& json) {
    uint32_t length = 0;
    for (int i = 0; i < 4; ++i) length |= uint32_t(uint8_t(glb[12 + i])) << (8 * i);
    std::string text = json.dump();
    text.resize((text.size() + 3) / 4 * 4, ' ');
    std::string binary = glb.substr(20 + length);  // its length, type and bytes
    auto word = [](uint32_t w) {
        std::string bytes;
        for (int i = 0; i < 4; ++i) bytes += char((w >> (8 * i)) & 0xff);
        return bytes;
    };
    return "glTF" + word(2) + word(uint32_t(12 + 8 + text.size() + binary.size())) +
           word(uint32_t(text.size())) + "JSON" + text + binary;
}

// What any other glTF reader sees: the slots alone (extras.illum taken out of every
// material) read back as the glTF file's own bindings, KHR_texture_transform to a
// float's rounding.
TEST(GltfTextureExport, GltfSlotsAloneGiveTheGltfBindings) {
    for (bool blend : {false, true}) {
        Scene scene = parseGltfScene(
            writeTexturedGltf(testing::outputPath(blend ? "texture-export-plain-blend"
                                                        : "texture-export-plain") +
                                  "/",
                              blend));
        for (GltfContainer container : {GltfContainer::Text, GltfContainer::Binary}) {
            const bool text = container == GltfContainer::Text;
            SCOPED_TRACE(std::string(text ? ".gltf" : ".glb") + (blend ? ", BLEND" : ""));
            const std::string bytes = exportGltf(scene, container).bytes;
            Json json = gltfJson(bytes);
            for (Json& material : json["materials"]) material.erase("extras");
            const Json& sampler =
                json["samplers"][json["textures"][0]["sampler"].get<int>()];
            EXPECT_EQ(sampler["magFilter"], 9728);
            EXPECT_EQ(sampler["wrapT"], 33648);
            std::string path = testing::freshOutputPath(
                std::string("texture-export-plain") + (blend ? "-blend" : "") +
                (text ? ".gltf" : ".glb"));
            std::ofstream(path, std::ios::binary)
                << (text ? json.dump() : withJson(bytes, json));
            Scene plain = parseGltfScene(path);
            expectSameTextures(scene, plain, false, 1e-6f);
        }
    }
}

// A broken extras.illum.textures is an error naming its key.
TEST(GltfTextureExport, BadIllumTexturesNameTheirKey) {
    Scene scene = parseGltfScene(
        writeTexturedGltf(testing::outputPath("texture-export-bad") + "/"));
    Json json = gltfJson(exportGltf(scene).bytes);
    size_t m = 0;
    while (m < json["materials"].size() &&
           !json["materials"][m]["extras"]["illum"].contains("textures"))
        ++m;
    ASSERT_LT(m, json["materials"].size());
    ASSERT_TRUE(
        json["materials"][m]["extras"]["illum"]["textures"].contains("baseColor"));
    const std::string key = "materials[" + std::to_string(m) + "].extras.illum.textures";
    auto message = [&](const Json& changed) {
        std::string path = testing::freshOutputPath("texture-export-bad.gltf");
        std::ofstream(path) << changed.dump();
        try {
            parseGltfScene(path);
        } catch (const SceneError& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    Json badImage = json;
    badImage["materials"][m]["extras"]["illum"]["textures"]["baseColor"]["image"] = 99;
    EXPECT_NE(message(badImage).find(key + ".baseColor.image"), std::string::npos)
        << message(badImage);
    Json badWrap = json;
    badWrap["materials"][m]["extras"]["illum"]["textures"]["normal"]["wrapS"] = "wobble";
    EXPECT_NE(message(badWrap).find("unknown wrap mode 'wobble'"), std::string::npos)
        << message(badWrap);
    Json unknownSlot = json;
    unknownSlot["materials"][m]["extras"]["illum"]["textures"]["glow"] = Json::object();
    EXPECT_NE(message(unknownSlot).find("glow"), std::string::npos)
        << message(unknownSlot);
}

}  // namespace
}  // namespace illum
