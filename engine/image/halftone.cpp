#include "engine/image/halftone.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <sstream>
#include <tuple>
#include <vector>

#include "engine/core/threads.h"
#include "engine/image/srgb.h"

namespace illum {

namespace {

// Runs body(firstRow, endRow) over the rows on at most `threads` threads (0: all).
template <typename Body>
void forRows(int height, int threads, Body body) {
    auto run = [&] {
        tbb::parallel_for(
            tbb::blocked_range<int>(0, height, 16),
            [&](const tbb::blocked_range<int>& rows) { body(rows.begin(), rows.end()); });
    };
    if (threads <= 0) {
        run();
    } else {
        tbb::task_arena arena(arenaThreads(threads));
        arena.execute(run);
    }
}

// One channel's thresholds: ranks 0..n-1 in a tile of side `period` repeated over the
// image, shifted by (dx, dy); rank k stands for the threshold (k + 1/2) / n, the middle
// of its step, so that over a tile a fraction f of the pixels rises within 1/(2n).
struct ScreenTile {
    std::vector<uint32_t> ranks;
    uint32_t n = 1;
    int period = 1;
    int dx = 0, dy = 0;
};

long positiveMod(long value, long modulus) {
    long r = value % modulus;
    return r < 0 ? r + modulus : r;
}

// The rational-tangent dot screen of halftone.h: cell vectors (p, q) and (-q, p); the
// pixel centre (x + 1/2, y + 1/2) lies at lattice coordinates u = (X p + Y q) / n,
// v = (-X q + Y p) / n, n = p^2 + q^2, so a pixel's class (its place in its cell) is
// (x p + y q mod n, -x q + y p mod n). Classes are ranked by their distance from the
// cell's centre (ties by angle), centre first; the centre gets the highest threshold,
// so that it darkens first.
ScreenTile dotScreen(int cell, double angleDegrees) {
    double radians = angleDegrees * 3.14159265358979323846 / 180.0;
    long p = std::lround(cell * std::cos(radians)),
         q = std::lround(cell * std::sin(radians));
    if (p == 0 && q == 0) p = 1;
    long n = p * p + q * q;
    long period =
        n / std::gcd(std::labs(p), std::labs(q));  // (period, 0) is in the lattice
    struct Place {
        long key, distance2;
        double angle;
    };
    std::vector<Place> places;
    std::vector<long> keys(size_t(period * period));
    for (long y = 0; y < period; ++y) {
        for (long x = 0; x < period; ++x) {
            long a = positiveMod(x * p + y * q, n), b = positiveMod(-x * q + y * p, n);
            long key = a * n + b;
            keys[size_t(y * period + x)] = key;
            // 2n (u - 1/2) and 2n (v - 1/2) of the centre, in integers.
            long u = positiveMod(2 * a + p + q, 2 * n) - n;
            long v = positiveMod(2 * b + p - q, 2 * n) - n;
            places.push_back({key, u * u + v * v, std::atan2(double(v), double(u))});
        }
    }
    auto byKey = [](const Place& l, const Place& r) { return l.key < r.key; };
    std::sort(places.begin(), places.end(), byKey);
    places.erase(
        std::unique(places.begin(), places.end(),
                    [](const Place& l, const Place& r) { return l.key == r.key; }),
        places.end());
    std::vector<Place> ranked = places;
    std::sort(ranked.begin(), ranked.end(), [](const Place& l, const Place& r) {
        return std::tie(l.distance2, l.angle, l.key) <
               std::tie(r.distance2, r.angle, r.key);
    });
    long classes = long(ranked.size());  // n
    std::vector<uint32_t> byClass(ranked.size());
    for (long rank = 0; rank < classes; ++rank) {
        auto at =
            std::lower_bound(places.begin(), places.end(), ranked[size_t(rank)], byKey);
        byClass[size_t(at - places.begin())] = uint32_t(classes - 1 - rank);
    }
    ScreenTile tile;
    tile.n = uint32_t(classes);
    tile.period = int(period);
    tile.ranks.resize(keys.size());
    for (size_t i = 0; i < keys.size(); ++i) {
        auto at =
            std::lower_bound(places.begin(), places.end(), Place{keys[i], 0, 0.0}, byKey);
        tile.ranks[i] = byClass[size_t(at - places.begin())];
    }
    return tile;
}

// The Bayer matrix of side n: M_2n = [[4 M_n, 4 M_n + 2], [4 M_n + 3, 4 M_n + 1]].
ScreenTile bayerScreen(int n) {
    std::vector<int> matrix{0};
    for (int side = 1; side < n; side *= 2) {
        std::vector<int> larger(size_t(4 * side * side));
        for (int y = 0; y < 2 * side; ++y) {
            for (int x = 0; x < 2 * side; ++x) {
                static constexpr int kQuadrant[2][2] = {{0, 2}, {3, 1}};
                int inner = matrix[size_t((y % side) * side + x % side)];
                larger[size_t(y * 2 * side + x)] =
                    4 * inner + kQuadrant[y / side][x / side];
            }
        }
        matrix = std::move(larger);
    }
    ScreenTile tile;
    tile.n = uint32_t(n * n);
    tile.period = n;
    for (int value : matrix) tile.ranks.push_back(uint32_t(value));
    return tile;
}

// Ulichney's void-and-cluster ("The void-and-cluster method for dither array
// generation", 1993) on a kBlueNoiseSide torus. Energies are sums of an integer Gaussian
// (sigma 1.5, cut at 7 pixels), so every choice is exact; ties go to the first pixel.
class VoidAndCluster {
  public:
    static constexpr int kSide = kBlueNoiseSide, kCount = kSide * kSide, kReach = 7;

    VoidAndCluster() {
        for (int dy = -kReach; dy <= kReach; ++dy) {
            for (int dx = -kReach; dx <= kReach; ++dx) {
                double weight = std::exp(-double(dx * dx + dy * dy) / (2.0 * 1.5 * 1.5));
                kernel_[size_t((dy + kReach) * (2 * kReach + 1) + dx + kReach)] =
                    std::llround(weight * double(1 << 24));
            }
        }
    }

    std::vector<uint16_t> ranks() {
        // A start of a tenth of the pixels, from a fixed-seed splitmix64.
        uint64_t state = 0x1dea5eedULL;
        int ones = kCount / 10;
        for (int placed = 0; placed < ones;) {
            state += 0x9e3779b97f4a7c15ULL;
            uint64_t z = state;
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
            int at = int((z ^ (z >> 31)) % uint64_t(kCount));
            if (!set_[size_t(at)]) {
                flip(at);
                ++placed;
            }
        }
        // The prototype: the tightest cluster moves to the largest void until it stays.
        for (int step = 0; step < 4 * kCount; ++step) {
            int cluster = extreme(true);
            flip(cluster);
            int gap = extreme(false);
            flip(gap);
            if (gap == cluster) break;
        }
        std::array<bool, kCount> prototype = set_;
        std::array<long long, kCount> prototypeEnergy = energy_;
        std::vector<uint16_t> rank(kCount);
        // Phase 1: the prototype's ones, tightest cluster last-ranked first.
        for (int r = ones - 1; r >= 0; --r) {
            int cluster = extreme(true);
            flip(cluster);
            rank[size_t(cluster)] = uint16_t(r);
        }
        // Phases 2 and 3: from the prototype, each new one in the largest void.
        set_ = prototype;
        energy_ = prototypeEnergy;
        for (int r = ones; r < kCount; ++r) {
            int gap = extreme(false);
            flip(gap);
            rank[size_t(gap)] = uint16_t(r);
        }
        return rank;
    }

  private:
    std::array<long long, (2 * kReach + 1) * (2 * kReach + 1)> kernel_{};
    std::array<bool, kCount> set_{};
    std::array<long long, kCount> energy_{};

    void flip(int at) {
        set_[size_t(at)] = !set_[size_t(at)];
        long long sign = set_[size_t(at)] ? 1 : -1;
        int x0 = at % kSide, y0 = at / kSide;
        for (int dy = -kReach; dy <= kReach; ++dy) {
            int y = (y0 + dy + kSide) % kSide;
            for (int dx = -kReach; dx <= kReach; ++dx) {
                int x = (x0 + dx + kSide) % kSide;
                energy_[size_t(y * kSide + x)] +=
                    sign *
                    kernel_[size_t((dy + kReach) * (2 * kReach + 1) + dx + kReach)];
            }
        }
    }

    // The set pixel of highest energy (tightest cluster), or the unset one of lowest
    // (largest void).
    int extreme(bool ofSet) const {
        int best = -1;
        for (int i = 0; i < kCount; ++i) {
            if (set_[size_t(i)] != ofSet) continue;
            if (best < 0 || (ofSet ? energy_[size_t(i)] > energy_[size_t(best)]
                                   : energy_[size_t(i)] < energy_[size_t(best)]))
                best = i;
        }
        return best;
    }
};

ScreenTile blueNoiseScreen() {
    ScreenTile tile;
    tile.n = kBlueNoiseSide * kBlueNoiseSide;
    tile.period = kBlueNoiseSide;
    const uint16_t* ranks = blueNoiseRanks();
    tile.ranks.assign(ranks, ranks + tile.n);
    return tile;
}

// Each channel's screen (one for grey).
std::array<ScreenTile, 3> screens(const HalftoneSettings& s) {
    std::array<ScreenTile, 3> tiles;
    switch (s.method) {
        case HalftoneMethod::Dots:
            if (s.grey) {
                tiles[0] = dotScreen(s.cell, s.angle);
            } else {
                tiles = {dotScreen(s.cell, s.angle - 30.0),
                         dotScreen(s.cell, s.angle + 30.0),
                         dotScreen(s.cell, s.angle - 45.0)};
            }
            break;
        case HalftoneMethod::Bayer:
            tiles[0] = tiles[1] = tiles[2] = bayerScreen(s.matrix);
            break;
        case HalftoneMethod::BlueNoise:
            tiles[0] = tiles[1] = tiles[2] = blueNoiseScreen();
            tiles[1].dx = kBlueNoiseSide / 2;
            tiles[2].dy = kBlueNoiseSide / 2;
            break;
        default:
            break;
    }
    return tiles;
}

// Codes 0..M onto tones 0..L and back.
struct Tones {
    uint64_t maxCode, top;  // M, L

    // The tone nearest `tone`'s share of the codes, as a code: round(k M / L).
    uint64_t code(uint64_t tone) const { return (2 * tone * maxCode + top) / (2 * top); }
};

// One channel's ordered dither: code c lies a fraction r / M of the way from tone
// floor(c L / M) (r = c L mod M) to the next, and rises where r / M > (k + 1/2) / n, in
// integers 2 n r > (2k + 1) M (never equal: M is odd). Both sides are kept per code and
// per tile pixel, below 2^32.
template <typename Code>
struct ChannelDither {
    std::vector<Code> lower, upper;
    std::vector<uint32_t> rise;  // 2 n r, per code
    std::vector<uint32_t> bar;   // (2k + 1) M, per tile pixel
    const ScreenTile* tile = nullptr;

    ChannelDither(const ScreenTile& screen, const Tones& tones) : tile(&screen) {
        size_t codes = size_t(tones.maxCode) + 1;
        lower.resize(codes);
        upper.resize(codes);
        rise.resize(codes);
        for (uint64_t c = 0; c < codes; ++c) {
            uint64_t scaled = c * tones.top, tone = scaled / tones.maxCode;
            lower[c] = Code(tones.code(tone));
            upper[c] = Code(tones.code(std::min(tone + 1, tones.top)));
            rise[c] = uint32_t(2 * uint64_t(screen.n) * (scaled % tones.maxCode));
        }
        for (uint32_t rank : screen.ranks)
            bar.push_back(uint32_t((2 * uint64_t(rank) + 1) * tones.maxCode));
    }

    const uint32_t* row(int y) const {
        return &bar[size_t((y + tile->dy) % tile->period) * size_t(tile->period)];
    }
    Code at(uint64_t c, uint32_t threshold) const {
        return rise[c] > threshold ? upper[c] : lower[c];
    }
};

// Rec. 709 luma of encoded codes, rounded: weights that sum to 1 exactly.
template <typename Code>
uint64_t lumaCode(const Code* rgb) {
    return (2126 * uint64_t(rgb[0]) + 7152 * uint64_t(rgb[1]) + 722 * uint64_t(rgb[2]) +
            5000) /
           10000;
}

template <typename Code>
void orderedDither(Code* codes, int width, int height, const HalftoneSettings& settings,
                   const Tones& tones, int threads) {
    std::array<ScreenTile, 3> tiles = screens(settings);
    int channels = settings.grey ? 1 : 3;
    std::vector<ChannelDither<Code>> dithers;
    for (int c = 0; c < channels; ++c) dithers.emplace_back(tiles[size_t(c)], tones);
    forRows(height, threads, [&](int firstRow, int endRow) {
        for (int y = firstRow; y < endRow; ++y) {
            Code* pixel = codes + size_t(y) * size_t(width) * 3;
            for (int c = 0; c < channels; ++c) {
                const ChannelDither<Code>& dither = dithers[size_t(c)];
                const uint32_t* bars = dither.row(y);
                int period = dither.tile->period, column = dither.tile->dx % period;
                for (int x = 0; x < width; ++x) {
                    Code* p = pixel + size_t(x) * 3;
                    if (settings.grey) {
                        p[0] = p[1] = p[2] = dither.at(lumaCode(p), bars[column]);
                    } else {
                        p[c] = dither.at(p[c], bars[column]);
                    }
                    if (++column == period) column = 0;
                }
            }
        }
    });
}

// Floyd and Steinberg's error diffusion in tone units, serpentine: even rows left to
// right, odd rows right to left, the weights mirrored with the direction. Errors that
// would leave the image are dropped.
template <typename Code>
void diffuseErrors(Code* codes, int width, int height, bool grey, const Tones& tones) {
    int channels = grey ? 1 : 3;
    size_t span = size_t(width + 2) * size_t(channels);  // a pixel of margin each side
    std::vector<double> current(span, 0.0), below(span, 0.0);
    double scale = double(tones.top) / double(tones.maxCode);
    for (int y = 0; y < height; ++y) {
        int step = y % 2 == 0 ? 1 : -1;
        std::fill(below.begin(), below.end(), 0.0);
        for (int i = 0; i < width; ++i) {
            int x = step > 0 ? i : width - 1 - i;
            Code* pixel = codes + (size_t(y) * size_t(width) + size_t(x)) * 3;
            for (int c = 0; c < channels; ++c) {
                uint64_t code = grey ? lumaCode(pixel) : uint64_t(pixel[c]);
                auto at = [&](int dx) {
                    return size_t(x + 1 + dx) * size_t(channels) + size_t(c);
                };
                double value = double(code) * scale + current[at(0)];
                double tone = std::clamp(std::floor(value + 0.5), 0.0, double(tones.top));
                double error = value - tone;
                current[at(step)] += error * (7.0 / 16.0);
                below[at(-step)] += error * (3.0 / 16.0);
                below[at(0)] += error * (5.0 / 16.0);
                below[at(step)] += error * (1.0 / 16.0);
                Code out = Code(tones.code(uint64_t(tone)));
                if (grey) {
                    pixel[0] = pixel[1] = pixel[2] = out;
                } else {
                    pixel[c] = out;
                }
            }
        }
        std::swap(current, below);
    }
}

template <typename Code>
void halftoneAny(Code* codes, int width, int height, const HalftoneSettings& settings,
                 int threads) {
    constexpr uint64_t kMaxCode = sizeof(Code) == 1 ? 255 : 65535;
    if (settings.method == HalftoneMethod::Off) return;
    // No finer tones than the codes: at M + 1 levels every code is a tone, and stays.
    uint64_t levels = std::min(uint64_t(settings.levels), kMaxCode + 1);
    Tones tones{kMaxCode, levels - 1};
    if (settings.method == HalftoneMethod::FloydSteinberg) {
        diffuseErrors(codes, width, height, settings.grey, tones);
    } else {
        orderedDither(codes, width, height, settings, tones, threads);
    }
}

std::string expectedInteger(int low, int high, const std::string& got) {
    return "expected an integer from " + std::to_string(low) + " to " +
           std::to_string(high) + ", got " + got;
}

bool isPowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

std::string quoted(const std::string& text) { return "'" + text + "'"; }

}  // namespace

std::optional<HalftoneProblem> validate(const HalftoneSettings& s) {
    if (s.levels < 2 || s.levels > kMaxHalftoneLevels)
        return HalftoneProblem{
            HalftoneField::Levels,
            expectedInteger(2, kMaxHalftoneLevels, std::to_string(s.levels))};
    if (s.cell < kMinHalftoneCell || s.cell > kMaxHalftoneCell)
        return HalftoneProblem{
            HalftoneField::Cell,
            expectedInteger(kMinHalftoneCell, kMaxHalftoneCell, std::to_string(s.cell))};
    if (!(s.angle >= -360.0 && s.angle <= 360.0)) {
        std::ostringstream got;
        got << s.angle;
        return HalftoneProblem{HalftoneField::Angle,
                               "expected degrees in [-360, 360], got " + got.str()};
    }
    if (!isPowerOfTwo(s.matrix) || s.matrix < 2 || s.matrix > kMaxBayerMatrix)
        return HalftoneProblem{HalftoneField::Matrix,
                               "expected 2, 4, 8 or 16, got " + std::to_string(s.matrix)};
    return std::nullopt;
}

std::optional<std::string> setHalftoneField(HalftoneSettings& settings,
                                            HalftoneField field,
                                            const std::string& text) {
    HalftoneSettings changed = settings;
    size_t used = 0;
    try {
        if (field == HalftoneField::Angle) {
            changed.angle = std::stod(text, &used);
        } else {
            long value = std::stol(text, &used);
            int clamped = int(std::clamp(value, -1L, long(kMaxHalftoneLevels) + 1));
            if (field == HalftoneField::Levels) changed.levels = clamped;
            if (field == HalftoneField::Cell) changed.cell = clamped;
            if (field == HalftoneField::Matrix) changed.matrix = clamped;
        }
    } catch (const std::exception&) {
        used = 0;
    }
    std::optional<HalftoneProblem> problem = validate(changed);
    if (used == 0 || used != text.size() || (problem && problem->field == field)) {
        switch (field) {
            case HalftoneField::Levels:
                return expectedInteger(2, kMaxHalftoneLevels, quoted(text));
            case HalftoneField::Cell:
                return expectedInteger(kMinHalftoneCell, kMaxHalftoneCell, quoted(text));
            case HalftoneField::Angle:
                return "expected degrees in [-360, 360], got " + quoted(text);
            case HalftoneField::Matrix:
                return "expected 2, 4, 8 or 16, got " + quoted(text);
        }
    }
    settings = changed;
    return std::nullopt;
}

std::string halftoneSummary(const HalftoneSettings& s) {
    if (s.method == HalftoneMethod::Off) return "";
    std::ostringstream text;
    for (const auto& [spelling, method] : kHalftoneMethodNames) {
        if (method == s.method) text << "halftone=" << spelling;
    }
    text << " levels=" << s.levels;
    if (s.method == HalftoneMethod::Dots)
        text << " cell=" << s.cell << " angle=" << s.angle;
    if (s.method == HalftoneMethod::Bayer) text << " matrix=" << s.matrix;
    text << " channels=" << (s.grey ? "grey" : "rgb");
    return text.str();
}

void halftoneCodes(uint8_t* codes, int width, int height,
                   const HalftoneSettings& settings, int threads) {
    halftoneAny(codes, width, height, settings, threads);
}

void halftoneCodes(uint16_t* codes, int width, int height,
                   const HalftoneSettings& settings, int threads) {
    halftoneAny(codes, width, height, settings, threads);
}

namespace {

template <typename Code>
Image halftoneAsCodes(const Image& linear, const HalftoneSettings& settings,
                      int threads) {
    constexpr float kMaxCode = sizeof(Code) == 1 ? 255.0f : 65535.0f;
    int width = linear.width(), height = linear.height();
    std::vector<Code> codes(size_t(width) * size_t(height) * 3);
    const float* values = width * height > 0 ? &linear.pixels().data()->r : nullptr;
    forRows(height, threads, [&](int firstRow, int endRow) {
        for (size_t i = size_t(firstRow) * size_t(width) * 3;
             i < size_t(endRow) * size_t(width) * 3; ++i) {
            if constexpr (sizeof(Code) == 1) {
                codes[i] = srgbCode8(values[i]);
            } else {
                codes[i] = Code(std::lround(linearToSrgb(values[i]) * kMaxCode));
            }
        }
    });
    halftoneCodes(codes.data(), width, height, settings, threads);
    Image encoded(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const Code* c = &codes[(size_t(y) * size_t(width) + size_t(x)) * 3];
            encoded.at(x, y) = Color(c[0] / kMaxCode, c[1] / kMaxCode, c[2] / kMaxCode);
        }
    }
    return encoded;
}

}  // namespace

Image halftoneEncoded(const Image& linear, const HalftoneSettings& settings, int bits,
                      int threads) {
    if (bits == 16) return halftoneAsCodes<uint16_t>(linear, settings, threads);
    return halftoneAsCodes<uint8_t>(linear, settings, threads);
}

Image halftoneLinear(const Image& linear, const HalftoneSettings& settings, int threads) {
    if (settings.method == HalftoneMethod::Off || settings.levels >= kMaxHalftoneLevels)
        return linear;
    return decodeSrgb(halftoneAsCodes<uint16_t>(linear, settings, threads));
}

const uint16_t* blueNoiseRanks() {
    static const std::vector<uint16_t> ranks = VoidAndCluster().ranks();
    return ranks.data();
}

}  // namespace illum
