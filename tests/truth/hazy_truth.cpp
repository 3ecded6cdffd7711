// The hazy truth: per pixel, five rays (the centre and +-edge_offset_px in x and y) against every face
// of every shape, each face intersected exactly in double precision. Each sample gives the set of
// classes a correct renderer may produce there (a set, because depths may tie, an alpha may sit at the
// cut-off, a colour change at the tolerance); a pixel's set is the union over its samples, and a pixel
// whose set straddles a class is ambiguous for that class.
#include "tests/truth/hazy_truth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/query/pixel_compare.hpp"  // kColorToleranceLevels: the tolerance is part of the rule reproduced
#include "tests/truth/pinhole_camera.hpp"

namespace synvis::truth {

HazyShape hazyShape(PlanarShape geometry, glm::dvec3 color, Surface surface, double alpha) {
    HazyShape s;
    s.geometry = std::move(geometry);
    s.surface = surface;
    s.color = color;
    s.alpha = alpha;
    return s;
}

Image alphaTexture(int width, int height, const std::vector<std::uint8_t>& alpha) {
    if (width < 1 || height < 1 || alpha.size() != std::size_t(width) * std::size_t(height))
        throw std::invalid_argument("alphaTexture: alpha must hold width * height values");
    Image image;
    image.path = "<cut-out alpha texture>";
    image.width = width;
    image.height = height;
    image.rgba.assign(alpha.size() * 4, 255);
    for (std::size_t i = 0; i < alpha.size(); ++i) image.rgba[i * 4 + 3] = alpha[i];
    return image;
}

const HazyTargetTruth* HazyTruthCounts::find(const std::string& name) const {
    for (const HazyTargetTruth& t : targets)
        if (t.name == name) return &t;
    return nullptr;
}

PlanarScene geometryOnly(const HazyScene& scene) {
    PlanarScene planar;
    for (const HazyShape& shape : scene.shapes) planar.shapes.push_back(shape.geometry);
    planar.observer = scene.observer;
    return planar;
}

Scene toSynvisScene(const HazyScene& hazy) {
    Scene scene = toSynvisScene(geometryOnly(hazy));
    scene.materials.clear();
    bool uses_texture = false;
    for (std::size_t i = 0; i < hazy.shapes.size(); ++i) {
        const HazyShape& shape = hazy.shapes[i];
        Material m;
        m.name = shape.geometry.name;
        m.color = glm::vec3(shape.color);
        if (shape.surface == Surface::Translucent) m.alpha = float(shape.alpha);
        if (shape.surface == Surface::CutOut) {
            m.texture = 0;
            m.alpha_cutoff = float(hazy.net.cutoff);
            uses_texture = true;
        }
        scene.materials.push_back(m);
        scene.objects[i].material = int(i);
    }
    if (uses_texture) scene.images = {hazy.net.image};
    scene.lights = hazy.lights;
    scene.fog = hazy.fog;
    scene.background = glm::vec3(hazy.background);
    return scene;
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The classes one target pixel can fall in; the reported counts are unions of them.
enum : unsigned {
    kNotCovered = 1u << 0,
    kVisibleClear = 1u << 1,        // colour unchanged, nothing translucent in front
    kVisibleThroughPane = 1u << 2,  // a pane in front that changes the colour too little to tell
    kHazyClear = 1u << 3,           // colour changed with nothing in front of the target: fog
    kHazyThroughPane = 1u << 4,     // colour changed by a pane in front
    kHidden = 1u << 5,              // something opaque is nearer
};
constexpr unsigned kCovered = kVisibleClear | kVisibleThroughPane | kHazyClear | kHazyThroughPane | kHidden;
constexpr unsigned kVisible = kVisibleClear | kVisibleThroughPane;
constexpr unsigned kHazy = kHazyClear | kHazyThroughPane;
constexpr unsigned kUnobstructed = kVisibleClear | kHazyClear;

// One planar face in world space, corners centre +- u +- v, with what it looks like from the eye.
struct Face {
    glm::dvec3 centre, u, v;
    int target = -1;  // target index of its shape, -1 for a non-target
    Surface surface = Surface::Opaque;
    double alpha = 1.0;
    glm::dvec3 lit{0.0};                   // material colour under the lights, the normal turned to the eye
    glm::dvec3 lit_in_shadow{0.0};         // ... without the shadowing light (the same where there is none)
    double fog_low = 1.0, fog_high = 1.0;  // range of exp(-density * distance) over the face
};

// Lambert from ambient and directional lights, the normal turned toward the eye (two-sided surfaces).
// A face's normal is the same at every vertex and the eye is on one side of its plane, so per-vertex
// (Gouraud) lighting gives this one colour all over it.
// `skip` (a light of scene.lights) is left out: the colour in its shadow.
glm::dvec3 litColour(const HazyScene& scene, const glm::dvec3& color, const Face& face, const Light* skip = nullptr) {
    glm::dvec3 n = glm::normalize(glm::cross(face.u, face.v));
    if (glm::dot(n, glm::dvec3(scene.observer.eye) - face.centre) < 0.0) n = -n;
    glm::dvec3 light(0.0);
    for (const Light& l : scene.lights) {
        if (l.type == Light::Type::Ambient) {
            light += glm::dvec3(l.color);
            continue;
        }
        if (&l == skip) continue;
        const glm::dvec3 to_light = -glm::normalize(glm::dvec3(l.direction));
        light += glm::dvec3(l.color) * std::max(glm::dot(n, to_light), 0.0);
    }
    return glm::clamp(color * light, 0.0, 1.0);
}

// The first directional light with shadows: the one the library's shadow map serves.
const Light* shadowingLight(const HazyScene& scene) {
    for (const Light& l : scene.lights)
        if (l.type == Light::Type::Directional && l.shadows) return &l;
    return nullptr;
}

// Fog is computed per vertex and interpolated; both that and the exact per-point value lie between
// the fog at the face's farthest corner and at its point nearest the eye.
void fogRange(const HazyScene& scene, Face& face) {
    if (scene.fog.density <= 0.0f) return;
    const glm::dvec3 eye(scene.observer.eye);
    const double uu = glm::dot(face.u, face.u), vv = glm::dot(face.v, face.v);
    const double s = std::clamp(glm::dot(eye - face.centre, face.u) / uu, -1.0, 1.0);
    const double r = std::clamp(glm::dot(eye - face.centre, face.v) / vv, -1.0, 1.0);
    const double nearest = glm::length(face.centre + s * face.u + r * face.v - eye);
    double farthest = 0.0;
    for (double a : {-1.0, 1.0})
        for (double b : {-1.0, 1.0})
            farthest = std::max(farthest, glm::length(face.centre + a * face.u + b * face.v - eye));
    face.fog_low = std::exp(-double(scene.fog.density) * farthest);
    face.fog_high = std::exp(-double(scene.fog.density) * nearest);
}

std::vector<Face> worldFaces(const HazyScene& scene) {
    std::vector<Face> out;
    int next_target = 0;
    for (const HazyShape& shape : scene.shapes) {
        const PlanarShape& g = shape.geometry;
        if (shape.surface == Surface::CutOut && g.kind != PlanarShape::Kind::Rectangle)
            throw std::invalid_argument("hazyTruth: cut-out shape '" + g.name + "' must be a rectangle");
        if (g.target && shape.surface != Surface::Opaque)
            throw std::invalid_argument("hazyTruth: target '" + g.name + "' must be opaque");
        Face base;
        base.target = g.target ? next_target++ : -1;
        base.surface = shape.surface;
        base.alpha = shape.surface == Surface::Translucent ? shape.alpha : 1.0;
        const glm::dmat3 r = rotationXYZ(g.rotation_deg);
        const glm::dvec3 ax = r[0] * g.half_extents.x, ay = r[1] * g.half_extents.y,
                         az = r[2] * g.half_extents.z;
        std::vector<std::pair<glm::dvec3, std::pair<glm::dvec3, glm::dvec3>>> planes;
        if (g.kind == PlanarShape::Kind::Rectangle) {
            planes.push_back({g.centre, {ax, ay}});
        } else {
            for (double side : {-1.0, 1.0}) {
                planes.push_back({g.centre + side * ax, {ay, az}});
                planes.push_back({g.centre + side * ay, {ax, az}});
                planes.push_back({g.centre + side * az, {ax, ay}});
            }
        }
        for (const auto& [centre, axes] : planes) {
            Face f = base;
            f.centre = centre;
            f.u = axes.first;
            f.v = axes.second;
            f.lit = litColour(scene, shape.color, f);
            f.lit_in_shadow = litColour(scene, shape.color, f, shadowingLight(scene));
            fogRange(scene, f);
            out.push_back(f);
        }
    }
    return out;
}

// Texel (column, row) with row 0 at v = 0: the image's bottom row, as the library uploads it.
double texelAlpha(const Image& image, int column, int row) {
    const std::size_t top_down_row = std::size_t(image.height - 1 - row);
    return image.rgba[(top_down_row * std::size_t(image.width) + std::size_t(column)) * 4 + 3] / 255.0;
}

int wrapTexel(int i, int n, bool repeat) { return repeat ? ((i % n) + n) % n : std::clamp(i, 0, n - 1); }

// GL_LINEAR sampling of level 0: texel centres at (i + 0.5) / width.
double filteredAlpha(const Image& image, double u, double v, bool repeat) {
    const double x = u * image.width - 0.5, y = v * image.height - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double fx = x - x0, fy = y - y0;
    const int i0 = wrapTexel(int(x0), image.width, repeat), i1 = wrapTexel(int(x0) + 1, image.width, repeat);
    const int j0 = wrapTexel(int(y0), image.height, repeat),
              j1 = wrapTexel(int(y0) + 1, image.height, repeat);
    return (1 - fx) * (1 - fy) * texelAlpha(image, i0, j0) + fx * (1 - fy) * texelAlpha(image, i1, j0) +
           (1 - fx) * fy * texelAlpha(image, i0, j1) + fx * fy * texelAlpha(image, i1, j1);
}

enum class Presence { Absent, Present, Either };

struct Hit {
    Presence presence = Presence::Absent;
    bool nominally_present = false;  // the one answer chosen where presence is Either
    double depth = kInfinity;        // along the view axis
    double window_depth = 1.0;       // GL's [0, 1] depth
};

struct Sampler {
    const HazyScene& scene;
    const PinholeCamera& camera;
    const HazyTruthOptions& options;

    double windowDepth(double t) const {
        const double n = camera.nearDepth(), f = camera.farDepth();
        return f / (f - n) * (1.0 - n / t);
    }

    Hit hit(const Face& face, const Ray& ray) const {
        Hit h;
        const glm::dvec3 normal = glm::cross(face.u, face.v);
        const double along = glm::dot(normal, ray.direction);
        if (std::abs(along) <= 1e-12 * glm::length(normal) * glm::length(ray.direction)) return h;  // edge-on
        const double t = glm::dot(normal, face.centre - ray.origin) / along;
        if (!(t >= camera.nearDepth() && t <= camera.farDepth())) return h;
        const glm::dvec3 p = ray.at(t) - face.centre;
        const double s = glm::dot(p, face.u) / glm::dot(face.u, face.u);
        const double r = glm::dot(p, face.v) / glm::dot(face.v, face.v);
        if (std::abs(s) > 1.0 || std::abs(r) > 1.0) return h;
        h.depth = t;
        h.window_depth = windowDepth(t);
        h.presence = presenceAt(face, s, r, h.nominally_present);
        return h;
    }

    // Whether a face is there at face coordinates (s, r) in [-1, 1]: a cut-out only where its alpha
    // passes the cut-off, Either where the alpha is too close to the cut-off to tell.
    Presence presenceAt(const Face& face, double s, double r, bool& nominally_present) const {
        nominally_present = true;
        if (face.surface != Surface::CutOut) return Presence::Present;
        // makeQuad's uvs: (0, 0) at (-w/2, -h/2), (1, 1) at (+w/2, +h/2).
        const double u = (s + 1.0) / 2.0, v = (r + 1.0) / 2.0;
        const double cutoff = scene.net.cutoff;
        const double repeat = filteredAlpha(scene.net.image, u, v, true);
        const double clamp = filteredAlpha(scene.net.image, u, v, false);
        const bool kept = repeat >= cutoff;
        const bool close = std::abs(repeat - cutoff) < options.alpha_margin ||
                           std::abs(clamp - cutoff) < options.alpha_margin || kept != (clamp >= cutoff);
        nominally_present = kept;
        return close ? Presence::Either : (kept ? Presence::Present : Presence::Absent);
    }

    // Does `face` stand between `from` and the light (toward `to_light`)?
    Presence blocksLight(const Face& face, const glm::dvec3& from, const glm::dvec3& to_light,
                         bool& nominally_present) const {
        nominally_present = false;
        const glm::dvec3 normal = glm::cross(face.u, face.v);
        const double along = glm::dot(normal, to_light);
        if (std::abs(along) <= 1e-12 * glm::length(normal)) return Presence::Absent;
        const double t = glm::dot(normal, face.centre - from) / along;
        if (!(t > 1e-9)) return Presence::Absent;
        const glm::dvec3 p = from + t * to_light - face.centre;
        const double s = glm::dot(p, face.u) / glm::dot(face.u, face.u);
        const double r = glm::dot(p, face.v) / glm::dot(face.v, face.v);
        if (std::abs(s) > 1.0 || std::abs(r) > 1.0) return Presence::Absent;
        return presenceAt(face, s, r, nominally_present);
    }

    struct ShadowState {
        bool maybe_lit = true, maybe_shadowed = false, nominally_shadowed = false;
    };

    // The shadowing light's view of point p on face `at`: blocked by any opaque or cut-out face (only
    // the faces of target `only_target` when >= 0: the target alone). A shadow map moves shadow edges
    // by about a texel, so p is also tried +-shadow_edge_margin along the face; where the tries
    // disagree both answers are possible.
    ShadowState shadowAt(const std::vector<Face>& faces, const Face& at, const glm::dvec3& p, int only_target) const {
        ShadowState state;
        const Light* light = shadowingLight(scene);
        if (!light) return state;
        const glm::dvec3 to_light = -glm::normalize(glm::dvec3(light->direction));
        const double m = options.shadow_edge_margin;
        const glm::dvec3 du = m * glm::normalize(at.u), dv = m * glm::normalize(at.v);
        const glm::dvec3 tries[5] = {p, p - du, p + du, p - dv, p + dv};
        state.maybe_lit = false;
        for (int i = 0; i < 5; ++i) {
            bool surely = false, maybe = false, nominal = false;
            for (const Face& f : faces) {
                if (&f == &at || f.surface == Surface::Translucent) continue;
                if (only_target >= 0 && f.target != only_target) continue;
                bool present = false;
                const Presence blocked = blocksLight(f, tries[i], to_light, present);
                surely |= blocked == Presence::Present;
                maybe |= blocked != Presence::Absent;
                nominal |= present;
            }
            state.maybe_shadowed |= maybe;
            state.maybe_lit |= !surely;
            if (i == 0) state.nominally_shadowed = nominal;
        }
        return state;
    }
};

struct ColourChange {
    bool maybe_visible = false, maybe_hazy = false;
    double rms_low = 0.0, rms_high = 0.0;  // RGB distance / sqrt(3), 0..1
    double midpoint_levels = 0.0;          // largest channel change, midway in its range, in 8-bit levels
};

// Whole-scene colour against the target-only colour (no fog) where the target is the front-most
// opaque surface, lit `scene_lit` in the scene and `alone_lit` alone (they differ where only the
// scene's casters shadow it), and `panes` (far to near) are blended over it. Every colour is affine in each face's
// fog factor, so each channel's difference takes its extremes at the corners of the fog ranges.
//
// The library calls a pixel hazy when some channel differs by more than kColorToleranceLevels after
// both renders are rounded to 8 bits. Rounding moves a difference by up to 1 level, 8-bit blending by
// another; so the change is surely hazy above tolerance + 3 levels and surely not below 0.5 level
// (where an unchanged colour, 0 exactly, lies).
ColourChange colourChange(const HazyScene& scene, const Face& target, const glm::dvec3& scene_lit,
                          const glm::dvec3& alone_lit, const std::vector<const Face*>& panes) {
    const glm::dvec3 fog(scene.fog.color);
    const std::size_t n = 1 + panes.size();
    glm::dvec3 low(kInfinity), high(-kInfinity);
    for (unsigned corner = 0; corner < (1u << n); ++corner) {
        const auto factor = [&](const Face& f, std::size_t bit) {
            return (corner >> bit) & 1u ? f.fog_high : f.fog_low;
        };
        glm::dvec3 c = glm::mix(fog, scene_lit, factor(target, 0));
        for (std::size_t p = 0; p < panes.size(); ++p) {
            const Face& pane = *panes[p];
            c = pane.alpha * glm::mix(fog, pane.lit, factor(pane, p + 1)) + (1.0 - pane.alpha) * c;
        }
        const glm::dvec3 d = c - alone_lit;
        low = glm::min(low, d);
        high = glm::max(high, d);
    }
    glm::dvec3 smallest(0.0), largest(0.0);  // |difference| per channel over the ranges
    for (int i = 0; i < 3; ++i) {
        smallest[i] = low[i] > 0.0 ? low[i] : (high[i] < 0.0 ? -high[i] : 0.0);
        largest[i] = std::max(std::abs(low[i]), std::abs(high[i]));
    }
    const double tolerance = kColorToleranceLevels;
    const double smallest_levels = 255.0 * std::max({smallest.x, smallest.y, smallest.z});
    const double largest_levels = 255.0 * std::max({largest.x, largest.y, largest.z});
    ColourChange change;
    change.maybe_hazy = largest_levels >= 0.5;
    change.maybe_visible = smallest_levels <= tolerance + 3.0;
    change.rms_low = std::sqrt(glm::dot(smallest, smallest) / 3.0);
    change.rms_high = std::sqrt(glm::dot(largest, largest) / 3.0);
    change.midpoint_levels = (smallest_levels + largest_levels) / 2.0;
    return change;
}

struct SampleClass {
    unsigned possible = 0;
    unsigned nominal = 0;
    double rms_low = kInfinity, rms_high = 0.0;  // over the hazy possibilities
};

SampleClass classify(const Sampler& sampler, const std::vector<Face>& faces, const std::vector<Hit>& hits,
                     const Ray& ray, int target) {
    const HazyScene& scene = sampler.scene;
    const double depth_epsilon = sampler.options.depth_epsilon;
    SampleClass out;
    // The target alone: its nearest face passes the depth test; faces tied with it may show instead.
    int front = -1;
    for (std::size_t f = 0; f < faces.size(); ++f)
        if (faces[f].target == target && hits[f].presence == Presence::Present &&
            (front < 0 || hits[f].depth < hits[std::size_t(front)].depth))
            front = int(f);
    if (front < 0) {
        out.possible = out.nominal = kNotCovered;
        return out;
    }
    const double depth = hits[std::size_t(front)].depth;
    const double window = hits[std::size_t(front)].window_depth;
    std::vector<const Face*> target_faces;
    for (std::size_t f = 0; f < faces.size(); ++f)
        if (faces[f].target == target && hits[f].presence == Presence::Present &&
            std::abs(hits[f].window_depth - window) <= depth_epsilon)
            target_faces.push_back(&faces[f]);

    // Opaque surfaces nearer than the target hide it; a tie or an alpha at the cut-off may.
    bool surely_hidden = false, maybe_hidden = false, nominally_hidden = false;
    std::vector<std::pair<double, const Face*>> sure_panes, tied_panes, nominal_panes;
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const Hit& h = hits[f];
        if (faces[f].target == target || h.presence == Presence::Absent) continue;
        const bool in_front = h.window_depth < window - depth_epsilon;
        const bool tied = !in_front && h.window_depth <= window + depth_epsilon;
        if (faces[f].surface == Surface::Translucent) {
            if (in_front) sure_panes.push_back({h.depth, &faces[f]});
            if (tied) tied_panes.push_back({h.depth, &faces[f]});
            if (h.depth < depth) nominal_panes.push_back({h.depth, &faces[f]});
            continue;
        }
        surely_hidden |= in_front && h.presence == Presence::Present;
        maybe_hidden |= in_front || tied;
        nominally_hidden |= h.nominally_present && h.depth < depth;
    }
    if (surely_hidden) {
        out.possible = out.nominal = kHidden;
        return out;
    }
    if (maybe_hidden) out.possible |= kHidden;

    // In the scene every opaque surface shadows the target; alone, only the target itself.
    const glm::dvec3 point = ray.at(depth);
    const Sampler::ShadowState in_scene = sampler.shadowAt(faces, faces[std::size_t(front)], point, -1);
    const Sampler::ShadowState alone = sampler.shadowAt(faces, faces[std::size_t(front)], point, target);
    const auto litUnder = [](const Face& face, bool shadowed) { return shadowed ? face.lit_in_shadow : face.lit; };
    const auto possibleStates = [](const Sampler::ShadowState& s) {
        std::vector<bool> states;
        if (s.maybe_lit) states.push_back(false);
        if (s.maybe_shadowed) states.push_back(true);
        return states;
    };

    // Panes far to near, as the library blends them.
    const auto farToNear = [](std::vector<std::pair<double, const Face*>> panes) {
        std::sort(panes.begin(), panes.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        std::vector<const Face*> sorted;
        for (const auto& p : panes) sorted.push_back(p.second);
        return sorted;
    };
    if (tied_panes.size() > 4)
        throw std::invalid_argument("hazyTruth: too many panes tied in depth with a target");
    for (unsigned subset = 0; subset < (1u << tied_panes.size()); ++subset) {
        std::vector<std::pair<double, const Face*>> panes = sure_panes;
        for (std::size_t i = 0; i < tied_panes.size(); ++i)
            if ((subset >> i) & 1u) panes.push_back(tied_panes[i]);
        const std::vector<const Face*> sorted = farToNear(panes);
        for (const Face* face : target_faces) {
            for (bool scene_shadowed : possibleStates(in_scene)) {
                for (bool alone_shadowed : possibleStates(alone)) {
                    const ColourChange c = colourChange(scene, *face, litUnder(*face, scene_shadowed),
                                                        litUnder(*face, alone_shadowed), sorted);
                    if (c.maybe_visible) out.possible |= sorted.empty() ? kVisibleClear : kVisibleThroughPane;
                    if (c.maybe_hazy) {
                        out.possible |= sorted.empty() ? kHazyClear : kHazyThroughPane;
                        out.rms_low = std::min(out.rms_low, c.rms_low);
                        out.rms_high = std::max(out.rms_high, c.rms_high);
                    }
                }
            }
        }
    }

    if (nominally_hidden) {
        out.nominal = kHidden;
    } else {
        const std::vector<const Face*> sorted = farToNear(nominal_panes);
        const Face& face = faces[std::size_t(front)];
        const ColourChange c = colourChange(scene, face, litUnder(face, in_scene.nominally_shadowed),
                                            litUnder(face, alone.nominally_shadowed), sorted);
        const bool hazy = c.maybe_hazy && (!c.maybe_visible || c.midpoint_levels > kColorToleranceLevels);
        if (sorted.empty())
            out.nominal = hazy ? kHazyClear : kVisibleClear;
        else
            out.nominal = hazy ? kHazyThroughPane : kVisibleThroughPane;
    }
    return out;
}

// Adds one pixel to a count: its nominal class decides the count, a set that straddles it the ambiguity.
void tally(unsigned nominal, unsigned possible, unsigned mask, std::uint64_t& count,
           std::uint64_t& ambiguous) {
    count += (nominal & mask) ? 1 : 0;
    ambiguous += ((possible & mask) && (possible & ~mask)) ? 1 : 0;
}

}  // namespace

HazyTruthCounts hazyTruth(const HazyScene& scene, const HazyTruthOptions& options) {
    const PinholeCamera camera(scene.observer);
    const std::vector<Face> faces = worldFaces(scene);
    const Sampler sampler{scene, camera, options};

    HazyTruthCounts counts;
    counts.width = camera.width();
    counts.height = camera.height();
    for (const HazyShape& shape : scene.shapes)
        if (shape.geometry.target) counts.targets.push_back({shape.geometry.name});
    const int target_count = int(counts.targets.size());
    std::vector<double> rms_low(counts.targets.size(), kInfinity), rms_high(counts.targets.size(), 0.0);

    const double o = options.edge_offset_px;
    const glm::dvec2 offsets[5] = {{0, 0}, {-o, 0}, {o, 0}, {0, -o}, {0, o}};  // the centre first: nominal
    std::vector<std::vector<Hit>> hits(5, std::vector<Hit>(faces.size()));
    for (int y = 0; y < camera.height(); ++y) {
        for (int x = 0; x < camera.width(); ++x) {
            Ray rays[5];
            for (int s = 0; s < 5; ++s) {
                rays[s] = camera.rayThrough(x + 0.5 + offsets[s].x, y + 0.5 + offsets[s].y);
                for (std::size_t f = 0; f < faces.size(); ++f)
                    hits[std::size_t(s)][f] = sampler.hit(faces[f], rays[s]);
            }
            for (int k = 0; k < target_count; ++k) {
                unsigned possible = 0, nominal = 0;
                for (int s = 0; s < 5; ++s) {
                    const SampleClass c = classify(sampler, faces, hits[std::size_t(s)], rays[s], k);
                    possible |= c.possible;
                    if (s == 0) nominal = c.nominal;
                    if (c.possible & kHazy) {
                        rms_low[std::size_t(k)] = std::min(rms_low[std::size_t(k)], c.rms_low);
                        rms_high[std::size_t(k)] = std::max(rms_high[std::size_t(k)], c.rms_high);
                    }
                }
                HazyTargetTruth& t = counts.targets[std::size_t(k)];
                tally(nominal, possible, kCovered, t.total, t.total_ambiguous);
                tally(nominal, possible, kVisible, t.visible, t.visible_ambiguous);
                tally(nominal, possible, kHazy, t.hazy, t.hazy_ambiguous);
                tally(nominal, possible, kHidden, t.hidden, t.hidden_ambiguous);
                tally(nominal, possible, kUnobstructed, t.unobstructed, t.unobstructed_ambiguous);
            }
        }
    }
    // The library averages round(RMS difference in levels) over its hazy pixels: each lies within the
    // range above, give or take the rounding of both renders (1 level) and of the average (half a level).
    const double rounding = 2.0 / 255.0;
    for (std::size_t k = 0; k < counts.targets.size(); ++k) {
        if (rms_low[k] == kInfinity) continue;
        counts.targets[k].min_color_difference = std::max(0.0, rms_low[k] - rounding);
        counts.targets[k].max_color_difference = std::min(1.0, rms_high[k] + rounding);
    }
    return counts;
}

}  // namespace synvis::truth
