#include "examples/synvis/bench_sweep.hpp"

#include <algorithm>

namespace synvis::cli {

std::string familyOf(const Reduction& reduction) {
    const std::string name = reduction.name();
    return name.substr(0, name.find(':'));
}

Result<int> largestTargetSide(Session& session, const Observer& observer, Algorithm algorithm) {
    QueryOptions query;
    query.reduction = *parseReduction("cpu");  // every back end has it
    Result<QueryResult> probe = session.evaluate(observer, algorithm, query);
    if (!probe) return probe.error();
    int side = 0;
    for (const TargetResult& t : probe->targets) side = std::max({side, t.screen_rect.width, t.screen_rect.height});
    return side;
}

std::vector<Reduction> strategiesToTry(int view_side, int rect_side, bool sparse) {
    std::vector<Reduction> out;
    for (Reduction::Kind kind : {Reduction::Kind::PingPong, Reduction::Kind::CopyReduce}) {
        for (int k = 1; k == 1 || (k <= view_side / 2 && k < rect_side); k *= sparse ? 4 : 2)
            out.push_back(Reduction{kind, k});
    }
    for (Reduction::Kind kind : {Reduction::Kind::Cpu, Reduction::Kind::Occlusion, Reduction::Kind::Compute,
                                 Reduction::Kind::Mipmap})
        out.push_back(Reduction{kind, 1});
    return out;
}

Result<ConfigResult> measureStrategies(Session& session, const Observer& observer, Algorithm algorithm,
                                       const std::vector<Reduction>& strategies, const MeasureOptions& options) {
    ConfigResult config;
    std::vector<std::string> refused_families;
    const QueryResult* reference = nullptr;
    QueryResult reference_copy;
    std::vector<StrategyResult> alive;

    const auto evaluate = [&](StrategyResult& s) -> Result<QueryResult> {
        QueryOptions query;
        query.reduction = s.reduction;
        Result<QueryResult> r = session.evaluate(observer, algorithm, query);
        if (options.after_query) options.after_query();
        if (!r) return r;
        if (!reference) {
            reference_copy = *r;
            reference = &reference_copy;
        } else if (s.counts_match && !sameCounts(*reference, *r)) {
            s.counts_match = false;
            config.mismatches.push_back(s.name + " counts " + countsChecksum(*r) + " where " + reference->reduction +
                                        " counts " + countsChecksum(*reference));
        }
        return r;
    };

    // The first evaluation of each strategy says whether the back end has it at all.
    for (const Reduction& reduction : strategies) {
        const std::string family = familyOf(reduction);
        if (std::find(refused_families.begin(), refused_families.end(), family) != refused_families.end()) continue;
        StrategyResult s;
        s.reduction = reduction;
        s.name = reduction.name();
        for (int w = 0; w < std::max(1, options.warmup); ++w) {
            Result<QueryResult> r = evaluate(s);
            if (!r && r.error().kind == ErrorKind::Unavailable) {
                refused_families.push_back(family);
                config.refused.push_back(family + ": " + r.error().message);
                break;
            }
            if (!r) return Error{r.error().kind, s.name + ": " + r.error().message};
            s.name = r->reduction;
            if (options.warmup == 0) s.runs.push_back(std::move(*r));  // no warm-up asked: it counts
        }
        if (std::find(refused_families.begin(), refused_families.end(), family) == refused_families.end())
            alive.push_back(std::move(s));
    }

    // Timed runs, round robin over the strategies.
    for (int run = options.warmup == 0 ? 1 : 0; run < options.runs; ++run)
        for (StrategyResult& s : alive) {
            Result<QueryResult> r = evaluate(s);
            if (!r) return Error{r.error().kind, s.name + ": " + r.error().message};
            s.runs.push_back(std::move(*r));
        }

    for (StrategyResult& s : alive) {
        const auto field = [&](double TimingMs::*member) {
            std::vector<double> v;
            for (const QueryResult& r : s.runs) v.push_back(r.timing_ms.*member);
            return v;
        };
        s.total = spreadOf(field(&TimingMs::total));
        s.render = medianOf(field(&TimingMs::render));
        s.compare = medianOf(field(&TimingMs::compare));
        s.reduce = medianOf(field(&TimingMs::reduce));
        s.gpu = medianGpuMs(s.runs);
        s.checksum = s.runs.empty() ? std::string() : countsChecksum(s.runs.front());
        config.strategies.push_back(std::move(s));
    }
    return config;
}

}  // namespace synvis::cli
