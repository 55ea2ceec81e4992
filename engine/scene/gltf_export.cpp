#include "engine/scene/gltf_export.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>

#include "engine/core/overloaded.h"
#include "engine/scene/detail/gltf_texture_writer.h"
#include "engine/scene/gltf_mapping.h"
#include "engine/scene/light.h"
#include "engine/scene/settings.h"

namespace illum {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

Json array(Vec3 v) { return Json::array({v.x, v.y, v.z}); }
Json array(glm::dvec3 v) { return Json::array({v.x, v.y, v.z}); }

// The rotation that turns -z onto `forward` and +y towards `up`, as glTF's [x, y, z, w].
Json rotationLookingAlong(glm::dvec3 forward, glm::dvec3 up) {
    glm::dvec3 back = -glm::normalize(forward);
    if (glm::length(glm::cross(up, back)) < 1e-9) {
        up = std::abs(back.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    }
    glm::dvec3 right = glm::normalize(glm::cross(up, back));
    glm::dvec3 trueUp = glm::cross(back, right);
    glm::dquat q = glm::quat_cast(glm::dmat3(right, trueUp, back));
    q = glm::normalize(q);
    return Json::array({q.x, q.y, q.z, q.w});
}

// The material as a scene file's "materials" entry writes it.
Json illumMaterial(const Material& m) {
    Json json = {{"ambient", array(m.ambient)},
                 {"diffuse", array(m.diffuse)},
                 {"specular", array(m.specular)},
                 {"shininess", m.shininess},
                 {"emission", array(m.emission)},
                 {"specularForm", name(m.specularForm)},
                 {"transparency", m.transparency},
                 {"refractiveIndex", m.refractiveIndex},
                 {"transmissionFilter", array(m.transmissionFilter)},
                 {"reflectance", array(m.reflectance)},
                 {"fresnel", name(m.fresnel)}};
    if (m.thin) json["thin"] = *m.thin;
    if (m.emitsLight) json["emitsLight"] = *m.emitsLight;
    if (m.birefringent()) {  // the scene file takes ordinaryIndex in place of the index
        json.erase("refractiveIndex");
        json["ordinaryIndex"] = m.refractiveIndex;
        json["extraordinaryIndex"] = m.extraordinaryIndex;
        json["opticAxis"] = array(m.opticAxis);
    }
    return json;
}

// The inverse of the import mapping, for other glTF readers; illum reads extras.illum.
Json gltfMaterial(const Material& m) {
    constexpr float kDielectricF0 = 0.04f;  // ior 1.5
    float shininess = std::max(m.shininess, 1.0f);
    Json material = {{"name", m.name},
                     {"pbrMetallicRoughness",
                      {{"baseColorFactor", {m.diffuse.r, m.diffuse.g, m.diffuse.b, 1.0f}},
                       {"metallicFactor", 0.0f},
                       {"roughnessFactor", roughnessFromShininess(shininess)}}}};
    Json extensions = Json::object();
    extensions["KHR_materials_specular"] = {
        {"specularColorFactor", array(m.specular / kDielectricF0)}};
    float brightest = std::max({m.emission.r, m.emission.g, m.emission.b});
    if (brightest > 0.0f) {
        float strength = std::max(brightest, 1.0f);
        material["emissiveFactor"] = array(m.emission / strength);
        if (strength > 1.0f)
            extensions["KHR_materials_emissive_strength"] = {
                {"emissiveStrength", strength}};
    }
    if (m.transparency > 0.0f) {
        extensions["KHR_materials_transmission"] = {
            {"transmissionFactor", m.transparency}};
        if (m.refractiveIndex >= 1.0f)
            extensions["KHR_materials_ior"] = {{"ior", m.refractiveIndex}};
    }
    material["extensions"] = extensions;
    material["extras"] = {{"illum", illumMaterial(m)}};
    return material;
}

Json illumAttenuation(const Attenuation& a) { return Json::array({a.a0, a.a1, a.a2}); }

// A light's samples as the scene file writes them: a count, or "auto" for 0.
Json illumSamples(int samples) { return samples == 0 ? Json("auto") : Json(samples); }

// A light glTF has no kind for (a strip, quad, disc, sphere or environment light) as a
// scene file's "lights" entry writes it, positions in the file's world space (the scene's
// plus `worldOrigin`); null for the punctual kinds and mesh lights (their object's
// material). The glTF reader reads them back from extras.illum.lights.
Json illumLight(const Light& light, glm::dvec3 worldOrigin) {
    auto at = [&](Vec3 p) { return array(worldOrigin + glm::dvec3(p)); };
    auto sampling = [](Json& json, const auto& shaped) {
        json["samples"] = illumSamples(shaped.samples);
        json["errorTarget"] = shaped.errorTarget;
        if (shaped.castShadows) json["castShadows"] = *shaped.castShadows;
    };
    auto surface = [&](Json json, const SurfaceEmission& emitter) {
        json["intensity"] = array(emitter.intensity);
        json["attenuation"] = illumAttenuation(emitter.attenuation);
        json["exponent"] = emitter.exponent;
        sampling(json, emitter);
        return json;
    };
    return std::visit(
        Overloaded{
            [](const PointLight&) { return Json(); },
            [](const DirectionalLight&) { return Json(); },
            [](const SpotLight&) { return Json(); },
            [&](const StripLight& strip) {
                Json points = Json::array(), intensity = Json::array();
                for (Vec3 p : strip.points) points.push_back(at(p));
                for (Color c : strip.intensity) intensity.push_back(array(c));
                Json json = {
                    {"type", "strip"},
                    {"points", points},
                    {"curve", strip.curve == StripCurve::Smooth ? "smooth" : "polyline"},
                    {"radius", strip.radius},
                    {"intensity", strip.intensity.size() == 1 ? intensity[0] : intensity},
                    {"attenuation", illumAttenuation(strip.attenuation)}};
                sampling(json, strip);
                return json;
            },
            [&](const QuadLight& quad) {
                return surface({{"type", "quad"},
                                {"corner", at(quad.corner)},
                                {"edge1", array(quad.edge1)},
                                {"edge2", array(quad.edge2)},
                                {"twoSided", quad.twoSided}},
                               quad);
            },
            [&](const DiscLight& disc) {
                return surface({{"type", "disc"},
                                {"center", at(disc.center)},
                                {"normal", array(disc.normal)},
                                {"radius", disc.radius},
                                {"twoSided", disc.twoSided}},
                               disc);
            },
            [&](const SphereLight& sphere) {
                return surface({{"type", "sphere"},
                                {"center", at(sphere.center)},
                                {"radius", sphere.radius}},
                               sphere);
            },
            [](const MeshLight&) { return Json(); },
            [&](const EnvironmentLight& sky) {
                if (sky.image) return Json();  // an image: left out, warned
                Json json = {{"type", "environment"},
                             {"intensity", array(sky.intensity)}};
                sampling(json, sky);
                return json;
            }},
        light);
}

// A quad, disc or sphere light's surface, for glTF readers that know only meshes: a
// mesh of `materialId` in scene space, front faces towards where it emits; nullopt for
// the other kinds.
std::optional<TriangleMesh> emitterSurface(const Light& light, int sphereSegments,
                                           uint32_t materialId) {
    TriangleMesh mesh;
    auto flat = [&](Vec3 normal) {
        mesh.normals.assign(mesh.positions.size(), glm::normalize(normal));
        mesh.materialIds.assign(mesh.triangles.size(), materialId);
        return mesh;
    };
    return std::visit(
        Overloaded{[](const PointLight&) { return std::optional<TriangleMesh>(); },
                   [](const DirectionalLight&) { return std::optional<TriangleMesh>(); },
                   [](const SpotLight&) { return std::optional<TriangleMesh>(); },
                   [](const StripLight&) { return std::optional<TriangleMesh>(); },
                   [&](const QuadLight& quad) {
                       mesh.positions = {quad.corner, quad.corner + quad.edge1,
                                         quad.corner + quad.edge1 + quad.edge2,
                                         quad.corner + quad.edge2};
                       mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
                       return std::optional(flat(glm::cross(quad.edge1, quad.edge2)));
                   },
                   [&](const DiscLight& disc) {
                       Vec3 tangent, bitangent;
                       discAxes(disc.normal, tangent, bitangent);
                       mesh.positions.push_back(disc.center);
                       for (uint32_t k = 0; k < uint32_t(kDiscFaceSegments); ++k) {
                           mesh.positions.push_back(
                               discRimPoint(disc, tangent, bitangent, int(k)));
                           mesh.triangles.push_back(
                               {0, 1 + k, 1 + (k + 1) % uint32_t(kDiscFaceSegments)});
                       }
                       return std::optional(flat(disc.normal));
                   },
                   [&](const SphereLight& sphere) {
                       return std::optional(tessellateSphere(sphere.center, sphere.radius,
                                                             sphereSegments, materialId));
                   },
                   [](const MeshLight&) { return std::optional<TriangleMesh>(); },
                   [](const EnvironmentLight&) { return std::optional<TriangleMesh>(); }},
        light);
}

// The material of a quad, disc or sphere light's surface: black but for its emission,
// the radiance camera rays see along its normal (pi I, raycast/surface.h's
// emitterEmission).
Material emitterMaterial(const SurfaceEmission& emitter, std::string name) {
    constexpr float kPi = 3.14159265358979f;
    Material m{std::move(name)};
    m.ambient = m.diffuse = m.specular = Color(0.0f);
    m.emission = kPi * emitter.intensity;
    return m;
}

// Colour and intensity as KHR_lights_punctual writes them: the colour's largest
// component becomes the intensity, in candela or lux (gltf_mapping.h; in double, so
// that the importer's inverse gives the float back).
void setIntensity(Json& light, Color intensity) {
    float largest = std::max({intensity.r, intensity.g, intensity.b});
    light["color"] = array(largest > 0.0f ? intensity / largest : Color(1.0f));
    light["intensity"] = photometricFromIntensity(double(largest));
}

class Writer {
  public:
    explicit Writer(const Scene& scene) : scene_(scene) {}

    // Appends `data` (4-byte aligned) as a buffer view; returns its index. Target 0: none
    // (an image's).
    size_t addView(const void* data, size_t bytes, int target) {
        size_t offset = buffer_.size();
        buffer_.append(static_cast<const char*>(data), bytes);
        buffer_.resize((buffer_.size() + 3) / 4 * 4, '\0');
        views_.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
        if (target != 0) views_.back()["target"] = target;
        return views_.size() - 1;
    }

    // Texture coordinates in glTF's (u, v), v down the image: the reader's (u, 1 - v)
    // inverted (exact for v in [0, 1] that came from a glTF file; an OBJ's v below 1/2
    // may move by a float's last bit).
    size_t addUvAccessor(const std::vector<Vec2>& uvs, size_t count) {
        std::vector<Vec2> gltf(count, Vec2(0.0f));
        for (size_t i = 0; i < uvs.size() && i < count; ++i)
            gltf[i] = Vec2(uvs[i].x, 1.0f - uvs[i].y);
        size_t view = addView(gltf.data(), gltf.size() * sizeof(Vec2), kArrayBuffer);
        accessors_.push_back({{"bufferView", view},
                              {"componentType", kFloat},
                              {"count", gltf.size()},
                              {"type", "VEC2"}});
        return accessors_.size() - 1;
    }

    size_t addVec3Accessor(const std::vector<Vec3>& values, bool bounds) {
        size_t view = addView(values.data(), values.size() * sizeof(Vec3), kArrayBuffer);
        Json accessor = {{"bufferView", view},
                         {"componentType", kFloat},
                         {"count", values.size()},
                         {"type", "VEC3"}};
        if (bounds && !values.empty()) {
            Vec3 low = values[0], high = values[0];
            for (Vec3 v : values) low = glm::min(low, v), high = glm::max(high, v);
            accessor["min"] = array(low);
            accessor["max"] = array(high);
        }
        accessors_.push_back(accessor);
        return accessors_.size() - 1;
    }

    size_t addIndexAccessor(const std::vector<uint32_t>& indices) {
        size_t view = addView(indices.data(), indices.size() * 4, kElementArrayBuffer);
        accessors_.push_back({{"bufferView", view},
                              {"componentType", kUnsignedInt},
                              {"count", indices.size()},
                              {"type", "SCALAR"}});
        return accessors_.size() - 1;
    }

    // One glTF mesh, a primitive per material it uses, placed at the world origin.
    void addMesh(const TriangleMesh& mesh, Json illumExtras = Json::object()) {
        size_t positions = addVec3Accessor(mesh.positions, true);
        size_t normals = addVec3Accessor(mesh.normals, false);
        Json attributes = {{"POSITION", positions}, {"NORMAL", normals}};
        // TEXCOORD_0.. without gaps, as glTF asks: an empty set below a filled one is
        // zeros.
        size_t sets = mesh.uvSets.size();
        while (sets > 0 && mesh.uvSets[sets - 1].empty()) --sets;
        for (size_t k = 0; k < sets; ++k)
            attributes["TEXCOORD_" + std::to_string(k)] =
                addUvAccessor(mesh.uvSets[k], mesh.positions.size());
        std::map<uint32_t, std::vector<uint32_t>> byMaterial;
        for (size_t t = 0; t < mesh.triangles.size(); ++t) {
            std::vector<uint32_t>& indices = byMaterial[mesh.materialIds[t]];
            for (int corner = 0; corner < 3; ++corner)
                indices.push_back(mesh.triangles[t][corner]);
        }
        Json primitives = Json::array();
        for (const auto& [material, indices] : byMaterial) {
            primitives.push_back({{"attributes", attributes},
                                  {"indices", addIndexAccessor(indices)},
                                  {"material", material},
                                  {"mode", 4}});
        }
        meshes_.push_back({{"name", mesh.name}, {"primitives", primitives}});
        Json node = {{"name", mesh.name}, {"mesh", meshes_.size() - 1}};
        if (mesh.thin) illumExtras["thin"] = *mesh.thin;
        if (!illumExtras.empty()) node["extras"] = {{"illum", illumExtras}};
        addNode(node);
    }

    void addNode(Json node) {
        // Scene space is world space less the eye: every node puts it back.
        if (!node.contains("translation"))
            node["translation"] = array(scene_.worldOrigin);
        nodes_.push_back(std::move(node));
    }

    // Adds a KHR_lights_punctual light; false (nothing added) for a light glTF has no
    // kind for.
    bool addLight(const Light& light) {
        Json gltf, illum = Json::object();
        Json node = Json::object();
        bool punctual = true;
        std::visit(
            Overloaded{[&](const PointLight& point) {
                           gltf["type"] = "point";
                           setIntensity(gltf, point.intensity);
                           illum["attenuation"] = illumAttenuation(point.attenuation);
                           if (point.castShadows)
                               illum["castShadows"] = *point.castShadows;
                           node["translation"] =
                               array(scene_.worldOrigin + glm::dvec3(point.position));
                       },
                       [&](const DirectionalLight& directional) {
                           gltf["type"] = "directional";
                           setIntensity(gltf, directional.intensity);
                           if (directional.castShadows)
                               illum["castShadows"] = *directional.castShadows;
                           node["rotation"] = rotationLookingAlong(
                               glm::dvec3(directional.direction), glm::dvec3(0, 1, 0));
                       },
                       [&](const SpotLight& spot) {
                           gltf["type"] = "spot";
                           setIntensity(gltf, spot.intensity);
                           double outer =
                               std::acos(std::clamp(double(spot.cosCutoff), 0.0, 1.0));
                           gltf["spot"] = {{"innerConeAngle", 0.0},
                                           {"outerConeAngle", std::max(outer, 1e-6)}};
                           illum["attenuation"] = illumAttenuation(spot.attenuation);
                           illum["cutoff"] =
                               std::acos(std::clamp(double(spot.cosCutoff), -1.0, 1.0)) *
                               180.0 / 3.14159265358979323846;
                           illum["exponent"] = spot.angularExponent;
                           if (spot.castShadows) illum["castShadows"] = *spot.castShadows;
                           node["translation"] =
                               array(scene_.worldOrigin + glm::dvec3(spot.position));
                           node["rotation"] = rotationLookingAlong(glm::dvec3(spot.axis),
                                                                   glm::dvec3(0, 1, 0));
                       },
                       [&](const StripLight&) { punctual = false; },
                       [&](const QuadLight&) { punctual = false; },
                       [&](const DiscLight&) { punctual = false; },
                       [&](const SphereLight&) { punctual = false; },
                       [&](const MeshLight&) { punctual = false; },
                       [&](const EnvironmentLight&) { punctual = false; }},
            light);
        if (!punctual) return false;
        gltf["extras"] = {{"illum", illum}};
        lights_.push_back(gltf);
        node["extensions"] = {{"KHR_lights_punctual", {{"light", lights_.size() - 1}}}};
        addNode(node);
        return true;
    }

    void addCamera() {
        const CameraSettings& camera = scene_.camera;
        constexpr double kPi = 3.14159265358979323846;
        cameras_.push_back(
            {{"type", "perspective"},
             {"perspective",
              {{"yfov", camera.fovYDegrees * kPi / 180.0},
               {"aspectRatio", double(camera.width) / camera.height},
               {"znear", 1e-3}}},
             {"extras",
              {{"illum", {{"width", camera.width}, {"height", camera.height}}}}}});
        Json node = {{"name", "camera"}, {"camera", 0}};
        node["translation"] = array(scene_.worldOrigin + glm::dvec3(camera.eye));
        node["rotation"] = rotationLookingAlong(glm::dvec3(camera.lookAt - camera.eye),
                                                glm::dvec3(camera.up));
        addNode(node);
    }

    // A quad, disc or sphere light's surface (emitterSurface) as an emitting mesh of a
    // material of its own, after the scene's, its node marked extras.illum.lightSurface:
    // the glTF reader skips it and reads the light from extras.illum.lights. False for
    // the other kinds.
    bool addLightSurface(const Light& light, size_t index, int sphereSegments) {
        uint32_t materialId = uint32_t(scene_.materials.size() + lightMaterials_.size());
        std::optional<TriangleMesh> surface =
            emitterSurface(light, sphereSegments, materialId);
        if (!surface) return false;
        surface->name =
            "light " + std::to_string(index) + " (" + lightKindName(light) + ")";
        std::visit(
            [&](const auto& kind) {
                if constexpr (std::is_base_of_v<SurfaceEmission,
                                                std::decay_t<decltype(kind)>>)
                    lightMaterials_.push_back(emitterMaterial(kind, surface->name));
            },
            light);
        addMesh(*surface, {{"lightSurface", true}});
        return true;
    }

    // The binary chunk's bytes (the .glb container), padded to 4 bytes.
    const std::string& buffer() const { return buffer_; }

    // The materials, their textures' images appended to the buffer.
    Json addMaterials(detail::GltfTextureWriter& textures,
                      std::vector<std::string>& warnings) {
        Json materials = Json::array();
        for (const Material& m : scene_.materials) {
            Json material = gltfMaterial(m);
            Json illum = material["extras"]["illum"];  // ordered_json moves its members
            textures.addMaterial(m, material, illum, warnings);
            material["extras"]["illum"] = illum;
            materials.push_back(material);
        }
        for (const Material& m : lightMaterials_) materials.push_back(gltfMaterial(m));
        return materials;
    }

    Json finish(const Json& materials, const detail::GltfTextureWriter& textures,
                const Json& extras, GltfContainer container) const {
        Json scene = {{"nodes", Json::array()}};
        for (size_t i = 0; i < nodes_.size(); ++i) scene["nodes"].push_back(i);
        Json used = {"KHR_lights_punctual", "KHR_materials_specular",
                     "KHR_materials_emissive_strength", "KHR_materials_transmission",
                     "KHR_materials_ior"};
        if (textures.transformed()) used.push_back("KHR_texture_transform");
        Json root = {{"asset", {{"version", "2.0"}, {"generator", "illum export"}}},
                     {"extensionsUsed", used},
                     {"scene", 0},
                     {"scenes", {scene}},
                     {"nodes", nodes_},
                     {"cameras", cameras_},
                     {"meshes", meshes_},
                     {"materials", materials}};
        if (!textures.empty()) {
            root["textures"] = textures.textures();
            root["samplers"] = textures.samplers();
            root["images"] = textures.images();
        }
        root["accessors"] = accessors_;
        root["bufferViews"] = views_;
        root["buffers"] = {{{"byteLength", buffer_.size()}}};
        root["extensions"] = {{"KHR_lights_punctual", {{"lights", lights_}}}};
        root["extras"] = {{"illum", extras}};
        if (container == GltfContainer::Text) {
            root["buffers"][0]["uri"] =
                "data:application/octet-stream;base64," + detail::base64(buffer_);
        }
        return root;
    }

  private:
    const Scene& scene_;
    std::string buffer_;
    Json views_ = Json::array(), accessors_ = Json::array(), meshes_ = Json::array(),
         nodes_ = Json::array(), cameras_ = Json::array(), lights_ = Json::array();
    std::vector<Material> lightMaterials_;  // the light surfaces', after the scene's
};

// What the scene file's "render" and "fog" say, and the ambient light and background.
Json sceneExtras(const Scene& scene) {
    Json render = Json::object();
    for (const SettingDefinition& setting :
         settingsTable()) {  // as the reader reads them
        if (setting.section != "render") continue;
        if (std::optional<SettingValue> value = setting.current(scene))
            std::visit(
                [&](const auto& v) {
                    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, glm::dvec3>)
                        render[std::string(setting.jsonKey)] = {v.x, v.y, v.z};
                    else
                        render[std::string(setting.jsonKey)] = v;
                },
                *value);
    }
    Json extras = {{"ambient", array(scene.ambientIntensity)},
                   {"background", array(scene.background)},
                   {"render", render}};
    Json lights = Json::array();
    for (const Light& light : scene.lights)
        if (Json json = illumLight(light, scene.worldOrigin); !json.is_null())
            lights.push_back(json);
    if (!lights.empty()) extras["lights"] = lights;
    if (scene.fog.enabled()) {
        extras["fog"] = {{"density", scene.fog.density},
                         {"color", array(scene.fog.color)},
                         {"background", scene.fog.background}};
    }
    return extras;
}

void appendWord(std::string& bytes, uint32_t word) {
    for (int i = 0; i < 4; ++i) bytes += char((word >> (8 * i)) & 0xff);  // little-endian
}

// glTF's binary container: a 12-byte header, then the JSON chunk (padded with spaces)
// and the BIN chunk (padded with zeros), each with its length and type.
std::string glb(std::string json, const std::string& binary) {
    json.resize((json.size() + 3) / 4 * 4, ' ');
    std::string bytes = "glTF";
    appendWord(bytes, 2);
    appendWord(bytes, uint32_t(12 + 8 + json.size() + 8 + binary.size()));
    appendWord(bytes, uint32_t(json.size()));
    bytes += "JSON";
    bytes += json;
    appendWord(bytes, uint32_t(binary.size()));
    bytes += std::string("BIN\0", 4);
    bytes += binary;
    return bytes;
}

// The meshes and spheres with a birefringent material whose transform turns its axis.
size_t turnedCrystals(const Scene& scene) {
    auto turns = [&](uint32_t materialId, const Mat3& orientation) {
        const Material& material = scene.materials[materialId];
        return material.birefringent() &&
               glm::length(sceneOpticAxis(material, orientation) - material.opticAxis) >
                   1e-6f;
    };
    size_t count = 0;
    for (const TriangleMesh& mesh : scene.meshes) {
        count += std::any_of(mesh.materialIds.begin(), mesh.materialIds.end(),
                             [&](uint32_t id) { return turns(id, mesh.orientation); });
    }
    for (const AnalyticSphere& sphere : scene.spheres)
        count += turns(sphere.materialId, sphere.orientation);
    return count;
}

}  // namespace

GltfExport exportGltf(const Scene& scene, GltfContainer container, int sphereSegments,
                      const SceneFiles& files) {
    GltfExport result;
    Writer writer(scene);
    // Images go in the buffer after the meshes' data (a .glb's binary chunk); a .gltf's
    // are data URIs of their own.
    detail::GltfTextureWriter textures(
        scene, files, container, [&](const std::string& bytes) {
            return writer.addView(bytes.data(), bytes.size(), 0);
        });
    writer.addCamera();
    for (const TriangleMesh& mesh : scene.meshes) writer.addMesh(mesh);
    for (const AnalyticSphere& sphere : scene.spheres) {
        const bool textured = sphere.materialId < scene.materials.size() &&
                              scene.materials[sphere.materialId].textured();
        TriangleMesh mesh = tessellateSphere(sphere.center, sphere.radius, sphereSegments,
                                             sphere.materialId, textured);
        mesh.name = sphere.name;
        mesh.thin = sphere.thin;
        writer.addMesh(mesh);
    }
    if (!scene.spheres.empty()) {
        result.warnings.push_back(std::to_string(scene.spheres.size()) +
                                  " analytic spheres written as UV spheres of " +
                                  std::to_string(sphereSegments) + " segments");
    }
    // Lights glTF has no kind for go in extras.illum.lights (sceneExtras); a quad, disc
    // or sphere light is also written as an emitting mesh, which other readers light
    // with. A mesh light is its object's emitting material, written with the mesh.
    size_t unseen = 0, images = 0;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (const auto* sky = std::get_if<EnvironmentLight>(&light); sky && sky->image) {
            ++images;
            continue;
        }
        if (!writer.addLight(light) &&
            !writer.addLightSurface(light, i, sphereSegments) &&
            !std::holds_alternative<MeshLight>(light))
            ++unseen;
    }
    if (unseen > 0) {
        result.warnings.push_back(std::to_string(unseen) +
                                  (unseen == 1
                                       ? " light (a strip or environment light) is"
                                       : " lights (strip or environment lights) are") +
                                  " kept for illum in extras.illum.lights only: other "
                                  "glTF readers have no such "
                                  "light");
    }
    if (images > 0) {
        result.warnings.push_back(std::to_string(images) +
                                  " environment light(s) with an image left out: the "
                                  "export does not carry environment images");
    }
    if (size_t turned = turnedCrystals(scene); turned > 0) {
        result.warnings.push_back(
            std::to_string(turned) + (turned == 1 ? " object turns" : " objects turn") +
            " a birefringent material's optic axis; the glTF file's meshes are in world "
            "space and keep the material's own axis");
    }
    Json materials = writer.addMaterials(textures, result.warnings);
    Json root = writer.finish(materials, textures, sceneExtras(scene), container);
    result.bytes = container == GltfContainer::Text ? root.dump(1) + "\n"
                                                    : glb(root.dump(), writer.buffer());
    return result;
}

}  // namespace illum
