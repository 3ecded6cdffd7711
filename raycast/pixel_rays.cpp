#include "raycast/pixel_rays.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "raycast/view_rays.hpp"

namespace synvis::raycast {

namespace {

struct Counts {
    std::uint64_t total = 0, clear = 0, reached = 0;
};

struct WorkerCounts {
    std::vector<Counts> targets;
    std::uint64_t rays = 0;
};

// Casts `rays` in packets of `width` (the last one partly filled).
template <class Cast>
void castInPackets(const std::vector<RaySpec>& rays, std::vector<RayHit>& hits, int width, Cast cast) {
    hits.resize(rays.size());
    const int step = std::max(width, 1) == 1 ? 16 : width;  // single rays: 16 per call, one by one
    for (std::size_t i = 0; i < rays.size(); i += std::size_t(step))
        cast(&rays[i], &hits[i], int(std::min<std::size_t>(std::size_t(step), rays.size() - i)), width);
}

}  // namespace

Result<PixelRayResult> castPixelRays(const EmbreeScene& scene, const Observer& observer, const PixelRayOptions& options) {
    if (options.supersampling < 1 || options.supersampling > 64)
        return badInput("raycast: supersampling " + std::to_string(options.supersampling) + " is not in [1, 64]");
    if (options.threads < 1 || options.threads > 256)
        return badInput("raycast: thread count " + std::to_string(options.threads) + " is not in [1, 256]");
    if (options.packet != 1 && options.packet != 4 && options.packet != 8 && options.packet != 16)
        return badInput("raycast: packet size " + std::to_string(options.packet) + " is not 1, 4, 8 or 16");
    if (observer.width <= 0 || observer.height <= 0)
        return badInput("raycast: observer " + observer.name + " has no pixels");
    for (const auto& at : options.positions)
        if (!(at[0] >= 0.0 && at[0] < 1.0 && at[1] >= 0.0 && at[1] < 1.0))
            return badInput("raycast: a sample position lies outside [0, 1) x [0, 1) of its pixel");

    const auto started = std::chrono::steady_clock::now();
    const ViewRays view(observer, scene.origin());
    const int s = options.supersampling;
    // Rows of samples: s per pixel row on the regular grid, s samples each per pixel; with listed
    // positions one row per position, one sample each per pixel.
    const auto& listed = options.positions;
    const int across = listed.empty() ? s : 1, rows_per_pixel = listed.empty() ? s : int(listed.size());
    const int samples_x = observer.width * across, samples_y = observer.height * rows_per_pixel;
    const int packet = scene.packetsSupported(options.packet) ? options.packet : 1;
    const std::vector<int>& targets = scene.targets();

    // Each target's screen rectangle, in samples: no sample outside it can show the target.
    std::vector<PixelRect> rects;
    for (int object : targets) {
        PixelRect r = view.screenRect(scene.bounds(object));
        rects.push_back({r.x0 * across, r.y0 * rows_per_pixel, r.x1 * across, r.y1 * rows_per_pixel});
    }

    std::atomic<int> next_row{0};
    const auto work = [&](WorkerCounts& out) {
        out.targets.assign(targets.size(), Counts{});
        std::vector<RaySpec> rays, alone_rays;
        std::vector<RayHit> hits, alone_hits;
        std::vector<int> alone_columns;
        for (int y; (y = next_row.fetch_add(1)) < samples_y;) {
            // The span of this row that needs whole-scene rays.
            int x0 = options.whole_view ? 0 : samples_x, x1 = options.whole_view ? samples_x : 0;
            for (const PixelRect& r : rects)
                if (!r.empty() && y >= r.y0 && y < r.y1) x0 = std::min(x0, r.x0), x1 = std::max(x1, r.x1);
            if (x0 >= x1) continue;
            double py = (y + 0.5) / s, dx = 0.5;
            if (!listed.empty()) {
                const auto& at = listed[std::size_t(y % rows_per_pixel)];
                py = y / rows_per_pixel + at[1];
                dx = at[0];
            }
            rays.clear();
            for (int x = x0; x < x1; ++x) rays.push_back(view.through((x + dx) / across, py));
            castInPackets(rays, hits, packet, [&](const RaySpec* r, RayHit* h, int n, int w) { scene.intersect(r, h, n, w); });
            out.rays += rays.size();

            for (std::size_t k = 0; k < targets.size(); ++k) {
                const PixelRect& r = rects[k];
                if (r.empty() || y < r.y0 || y >= r.y1) continue;
                Counts& c = out.targets[k];
                alone_rays.clear();
                alone_columns.clear();
                for (int x = r.x0; x < r.x1; ++x) {
                    const RayHit& hit = hits[std::size_t(x - x0)];
                    if (hit.object == targets[k]) {
                        // Front-most opaque surface: surely covered when alone too.
                        ++c.total;
                        ++c.reached;
                        if (!hit.through_translucent) ++c.clear;
                    } else {
                        alone_rays.push_back(rays[std::size_t(x - x0)]);
                        alone_columns.push_back(x);
                    }
                }
                castInPackets(alone_rays, alone_hits, packet, [&](const RaySpec* ar, RayHit* ah, int n, int w) {
                    scene.intersectTargetAlone(int(k), ar, ah, n, w);
                });
                out.rays += alone_rays.size();
                for (const RayHit& hit : alone_hits) c.total += hit.object == targets[k] ? 1 : 0;
            }
        }
    };

    const int thread_count = std::min(options.threads, std::max(1, samples_y));
    std::vector<WorkerCounts> partial(static_cast<std::size_t>(thread_count));
    std::vector<std::thread> workers;
    for (int i = 1; i < thread_count; ++i) workers.emplace_back(work, std::ref(partial[std::size_t(i)]));
    work(partial[0]);
    for (std::thread& w : workers) w.join();

    PixelRayResult result;
    result.width = observer.width;
    result.height = observer.height;
    result.supersampling = s;
    result.packet = packet;
    result.threads = thread_count;
    for (std::size_t k = 0; k < targets.size(); ++k) {
        PixelRayTarget t;
        t.name = scene.scene().objects[std::size_t(targets[k])].name;
        for (const WorkerCounts& p : partial) {
            t.total += p.targets[k].total;
            t.clear += p.targets[k].clear;
            t.reached += p.targets[k].reached;
        }
        if (t.total) {
            t.clear_fraction = double(t.clear) / double(t.total);
            t.reached_fraction = double(t.reached) / double(t.total);
        }
        result.targets.push_back(t);
    }
    for (const WorkerCounts& p : partial) result.rays += p.rays;
    result.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    return result;
}

}  // namespace synvis::raycast
