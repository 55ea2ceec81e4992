// Each light with a shape's convergence against its closed form (docs/area-lights.md):
// for 4 to 4096 samples, the worst relative error of a Lambert receiver's intensity
// over a set of receivers near and far, through the scalar core. Prints the table and,
// with --out FILE, plots it as SVG (samples against worst error, both logarithmic).
//   illum_light_convergence --out docs/area-lights/convergence.svg

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench/figure_support.h"
#include "engine/scene/mesh_lights.h"
#include "engine/shading/phong.h"
#include "tests/strip_reference.h"
#include "tests/surface_light_reference.h"
#include "tools/plot.h"

namespace illum {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Receiver {
    Vec3 position, normal;
    double exact;  // the closed form's value
};

// What `light` alone gives a Lambert receiver (k_d = 1, nothing else).
double intensityFrom(const Light& light, const Receiver& r) {
    Material material;
    material.ambient = Color(0.0f);
    material.diffuse = Color(1.0f);
    material.specular = Color(0.0f);
    std::vector<Light> lights{light};
    LightingEnvironment environment{lights};
    ShadingPoint point{r.position, r.normal, r.normal, &material};
    return shade(point, environment).r;
}

struct Kind {
    std::string name;
    std::function<Light(int samples)> make;
    std::vector<Receiver> receivers;
};

// A 1 x 0.6 rectangle at height 1 facing down, cut into columns x rows cells; cell
// (i, k) of emission pi (even) or pi / 4 (odd) when `checker`.
struct Panel {
    int columns, rows;
    bool checker;
    Vec3 corner(int i, int k) const {
        return Vec3(-0.5f + float(i) / float(columns), 1.0f,
                    -0.3f + 0.6f * float(k) / float(rows));
    }
    double intensity(int i, int k) const {
        return checker && (i + k) % 2 == 1 ? 0.25 : 1.0;
    }
    double exact(const Vec3& p, const Vec3& n) const {
        double sum = 0.0;
        for (int i = 0; i < columns; ++i)
            for (int k = 0; k < rows; ++k)
                sum += references::polygonIrradiance(
                    {corner(i, k), corner(i + 1, k), corner(i + 1, k + 1),
                     corner(i, k + 1)},
                    glm::dvec3(p), glm::dvec3(n), intensity(i, k));
        return sum;
    }
    MeshLight light(int samples) const {
        std::vector<EmittingTriangle> triangles;
        for (int i = 0; i < columns; ++i) {
            for (int k = 0; k < rows; ++k) {
                Vec3 a = corner(i, k), b = corner(i + 1, k), c = corner(i + 1, k + 1),
                     d = corner(i, k + 1);
                Color c0(float(intensity(i, k)));
                triangles.push_back({a, b - a, c - a, c0});
                triangles.push_back({a, c - a, d - a, c0});
            }
        }
        MeshLight mesh;
        mesh.samples = samples;
        mesh.twoSided = false;
        mesh.triangles = std::make_shared<const EmittingTriangles>(
            emittingTriangles(std::move(triangles)));
        return mesh;
    }
};

std::vector<Kind> kinds() {
    std::vector<Kind> out;
    // Receivers below a light at height 1, near and far, beside it, facing up.
    auto below = [](const std::function<double(const Vec3&, const Vec3&)>& exact) {
        std::vector<Receiver> receivers;
        for (float depth : {0.05f, 0.2f, 0.6f, 2.0f, 8.0f})
            for (float x : {-1.5f, -0.2f, 0.0f, 0.4f, 2.0f}) {
                Vec3 p(x, 1.0f - depth, 0.1f), n(0, 1, 0);
                receivers.push_back({p, n, exact(p, n)});
            }
        return receivers;
    };
    out.push_back({"strip",
                   [](int samples) {
                       StripLight strip;
                       strip.points = {Vec3(-1, 1, 0), Vec3(1, 1, 0)};
                       strip.attenuation = Attenuation{0.0f, 0.0f, 1.0f};
                       strip.samples = samples;
                       strip.path = makeStripPath(strip);
                       return Light(strip);
                   },
                   below([](const Vec3& p, const Vec3& n) {
                       return references::straightStripIrradiance(
                           {-1, 1, 0}, {1, 1, 0}, glm::dvec3(p), glm::dvec3(n), 1.0);
                   })});
    Panel quadPanel{1, 1, false};
    out.push_back(
        {"quad",
         [](int samples) {
             QuadLight quad;
             quad.corner = Vec3(-0.5f, 1.0f, -0.3f);
             quad.edge1 = Vec3(1, 0, 0);
             quad.edge2 = Vec3(0, 0, 0.6f);
             quad.samples = samples;
             return Light(quad);
         },
         below([=](const Vec3& p, const Vec3& n) { return quadPanel.exact(p, n); })});
    {
        std::vector<Receiver> axis;
        for (float depth : {0.05f, 0.1f, 0.2f, 0.4f, 0.8f, 1.6f, 3.2f, 8.0f})
            axis.push_back({Vec3(0, 1.0f - depth, 0), Vec3(0, 1, 0),
                            references::discAxisIrradiance(0.5, depth, 1.0, 1.0)});
        out.push_back({"disc (axis)",
                       [](int samples) {
                           DiscLight disc;
                           disc.center = Vec3(0, 1, 0);
                           disc.normal = Vec3(0, -1, 0);
                           disc.radius = 0.5f;
                           disc.samples = samples;
                           return Light(disc);
                       },
                       axis});
    }
    {
        std::vector<Receiver> around;
        for (float distance : {0.55f, 0.8f, 1.5f, 4.0f, 20.0f})
            for (float tilt : {0.0f, 0.6f, 1.2f, 1.5f}) {
                Vec3 normal(std::sin(tilt), std::cos(tilt), 0.0f);
                around.push_back(
                    {Vec3(0, -distance, 0), normal,
                     references::sphereIrradiance(0.5, distance, tilt, 1.0)});
            }
        out.push_back({"sphere",
                       [](int samples) {
                           SphereLight sphere;
                           sphere.radius = 0.5f;
                           sphere.samples = samples;
                           return Light(sphere);
                       },
                       around});
    }
    Panel checker{100, 50, true};
    out.push_back(
        {"mesh, 10k tris", [=](int samples) { return Light(checker.light(samples)); },
         below([=](const Vec3& p, const Vec3& n) { return checker.exact(p, n); })});
    {
        std::vector<Receiver> open;
        for (int i = 0; i < 24; ++i) {
            double phi = 2.4 * i, y = 1.0 - 2.0 * (i + 0.5) / 24.0;
            double r = std::sqrt(1.0 - y * y);
            open.push_back(
                {Vec3(float(i), 0.0f, 0.0f),
                 Vec3(float(r * std::cos(phi)), float(y), float(r * std::sin(phi))),
                 1.0});
        }
        out.push_back({"environment",
                       [](int samples) {
                           EnvironmentLight sky;
                           sky.samples = samples;
                           return Light(sky);
                       },
                       open});
    }
    return out;
}

int run(int argc, char** argv) {
    std::string out;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg == "--out" && i + 1 < argc) {
            out = argv[++i];
        } else {
            std::fprintf(stderr, "usage: illum_light_convergence [--out FILE.svg]\n");
            return 2;
        }
    }
    const int counts[] = {4, 16, 64, 256, 1024, 4096};
    std::vector<PlotPoint> points;
    PlotAxes axes;
    axes.title = "Lights with a shape: worst relative error against the closed form";
    axes.xLabel = "samples per shaded point";
    axes.yLabel = "worst relative error over the receivers";
    axes.logX = axes.logY = true;
    axes.showFront = false;
    std::vector<Kind> all = kinds();
    std::printf("%-16s", "kind \\ samples");
    for (int n : counts) std::printf(" %9d", n);
    std::printf("\n");
    for (size_t s = 0; s < all.size(); ++s) {
        const Kind& kind = all[s];
        axes.seriesNames.push_back(kind.name);
        std::printf("%-16s", kind.name.c_str());
        for (int n : counts) {
            Light light = kind.make(n);
            double worst = 0.0;
            for (const Receiver& r : kind.receivers)
                worst =
                    std::max(worst, std::abs(intensityFrom(light, r) / r.exact - 1.0));
            std::printf(" %9.2e", worst);
            points.push_back({double(n), std::max(worst, 1e-7), "", int(s), 0, false});
        }
        std::printf("\n");
    }
    if (!out.empty()) {
        writeScatterSvg(out, points, axes);
        std::printf("plot: %s\n", out.c_str());
    }
    return 0;
}

}  // namespace
}  // namespace illum

int main(int argc, char** argv) {
    return illum::bench::runMain("illum_light_convergence", illum::run, argc, argv);
}
