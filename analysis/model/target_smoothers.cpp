#include "analysis/model/target_smoothers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace holostep::model {
namespace {

constexpr double kPi = 3.14159265358979323846;
struct Point {
  double x, y, c, s;
};

Point point_of(double dx, double dy, double gamma_deg) {
  const double g = gamma_deg * kPi / 180.0;
  return {dx, dy, std::cos(g), std::sin(g)};
}

double quantise(double v, double unit) { return static_cast<double>(std::lround(v / unit)) * unit; }

}  // namespace

std::string SmootherSpec::name() const {
  char buf[96];
  if (kind == Kind::kKnn) {
    std::snprintf(buf, sizeof buf, "knn k %d gamma_scale_bh %g", k, gamma_scale_bh);
  } else {
    std::snprintf(buf, sizeof buf, "kernel h %g gamma_scale_bh %g", bandwidth_bh, gamma_scale_bh);
  }
  return buf;
}

std::vector<SmootherSpec> smoother_specs(const FitSettings& settings) {
  std::vector<SmootherSpec> out;
  // Simplest first: the most neighbours, the widest kernels, the largest gamma scale (which
  // pools targets of several re-orientations) last among equals.
  std::vector<int> ks = settings.smoother_ks;
  std::sort(ks.rbegin(), ks.rend());
  std::vector<double> hs = settings.smoother_bandwidths_bh;
  std::sort(hs.rbegin(), hs.rend());
  for (int k : ks) {
    for (double s : settings.smoother_gamma_scales_bh) {
      SmootherSpec spec;
      spec.kind = SmootherSpec::Kind::kKnn;
      spec.k = k;
      spec.gamma_scale_bh = s;
      out.push_back(spec);
    }
  }
  for (double h : hs) {
    for (double s : settings.smoother_gamma_scales_bh) {
      SmootherSpec spec;
      spec.kind = SmootherSpec::Kind::kKernel;
      spec.bandwidth_bh = h;
      spec.gamma_scale_bh = s;
      out.push_back(spec);
    }
  }
  return out;
}

bool smoother_storable(const SmootherSpec& spec, const FitSettings& settings, bool aggregate_only) {
  return !(aggregate_only && spec.kind == SmootherSpec::Kind::kKnn &&
           spec.k < settings.min_aggregate_count);
}

runtime::TargetGrid grid_frame(const Samples& s, const FitSettings& settings) {
  runtime::TargetGrid g;
  double lo[2] = {0.0, 0.0};
  double hi[2] = {0.0, 0.0};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double v[2] = {s[i]->dx_bh, s[i]->dy_bh};
    for (int a = 0; a < 2; ++a) {
      lo[a] = i == 0 ? v[a] : std::min(lo[a], v[a]);
      hi[a] = i == 0 ? v[a] : std::max(hi[a], v[a]);
    }
  }
  double step = settings.grid_step_bh;
  const double span = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  const int cap = runtime::kMaxGridNodesPerAxis - 2;
  if (span / step > cap) step = std::ceil(span / cap * 100.0) / 100.0;
  int n[2];
  double first[2];
  for (int a = 0; a < 2; ++a) {
    const double i0 = std::floor(lo[a] / step);
    const double i1 = std::ceil(hi[a] / step);
    first[a] = i0 * step;
    n[a] = std::max(1, static_cast<int>(i1 - i0) + 1);
  }
  g.dx0_bh = first[0];
  g.dy0_bh = first[1];
  g.step_bh = step;
  g.nx = n[0];
  g.ny = n[1];
  g.gamma_nodes = runtime::kGammaBinCount;
  return g;
}

namespace {

// The distance separates into a planar part (per planar node) and a gamma part (per gamma
// node): planar[xy][t] and chord[g][t] for the training targets t.
struct Parts {
  std::size_t nt = 0;
  int nxy = 0;
  std::vector<double> planar;
  std::vector<double> chord;
};

Parts distance_parts(const runtime::TargetGrid& frame, const std::vector<Point>& pts) {
  Parts d;
  d.nt = pts.size();
  d.nxy = frame.nx * frame.ny;
  d.planar.resize(static_cast<std::size_t>(d.nxy) * d.nt);
  for (int yi = 0; yi < frame.ny; ++yi) {
    for (int xi = 0; xi < frame.nx; ++xi) {
      const double x = frame.node_dx(xi);
      const double y = frame.node_dy(yi);
      double* row = &d.planar[(static_cast<std::size_t>(yi) * frame.nx + xi) * d.nt];
      for (std::size_t t = 0; t < d.nt; ++t) {
        row[t] = (x - pts[t].x) * (x - pts[t].x) + (y - pts[t].y) * (y - pts[t].y);
      }
    }
  }
  d.chord.resize(static_cast<std::size_t>(frame.gamma_nodes) * d.nt);
  for (int gi = 0; gi < frame.gamma_nodes; ++gi) {
    const Point g = point_of(0.0, 0.0, frame.node_gamma_deg(gi));
    for (std::size_t t = 0; t < d.nt; ++t) {
      const double ec = g.c - pts[t].c;
      const double es = g.s - pts[t].s;
      d.chord[gi * d.nt + t] = ec * ec + es * es;
    }
  }
  return d;
}

std::vector<Point> points_of(const Samples& s, const std::vector<int>& train) {
  std::vector<Point> pts(train.size());
  for (std::size_t t = 0; t < train.size(); ++t) {
    const EpisodeSample& e = *s[train[t]];
    pts[t] = point_of(e.dx_bh, e.dy_bh, e.gamma_deg);
  }
  return pts;
}

std::vector<double> knn_scales(const std::vector<SmootherSpec>& specs) {
  std::vector<double> scales;
  for (const SmootherSpec& sp : specs) {
    if (sp.kind == SmootherSpec::Kind::kKnn &&
        std::find(scales.begin(), scales.end(), sp.gamma_scale_bh) == scales.end()) {
      scales.push_back(sp.gamma_scale_bh);
    }
  }
  return scales;
}

int knn_reach(const std::vector<SmootherSpec>& specs, std::size_t train) {
  int kmax = 0;
  for (const SmootherSpec& sp : specs) {
    if (sp.kind == SmootherSpec::Kind::kKnn) kmax = std::max(kmax, sp.k);
  }
  return std::min<int>(kmax, static_cast<int>(train));
}

}  // namespace

NeighbourLists neighbour_lists(const std::vector<SmootherSpec>& specs,
                               const runtime::TargetGrid& frame, const Samples& s,
                               const std::vector<int>& train) {
  NeighbourLists out;
  out.scales = knn_scales(specs);
  out.kmax = knn_reach(specs, train.size());
  if (out.kmax == 0 || out.scales.empty()) return out;
  const std::vector<Point> pts = points_of(s, train);
  const Parts d = distance_parts(frame, pts);
  const std::size_t per_node = out.scales.size() * out.kmax;
  out.lists.resize(frame.node_count() * per_node);
  std::vector<std::pair<double, int>> best(out.kmax);
  for (int gi = 0; gi < frame.gamma_nodes; ++gi) {
    for (int xy = 0; xy < d.nxy; ++xy) {
      const double* p = &d.planar[static_cast<std::size_t>(xy) * d.nt];
      const double* c = &d.chord[static_cast<std::size_t>(gi) * d.nt];
      const std::size_t node = static_cast<std::size_t>(gi) * d.nxy + xy;
      for (std::size_t k = 0; k < out.scales.size(); ++k) {
        // The kmax nearest by insertion into a sorted list; equal distances keep the earlier
        // episode first.
        const double s2 = out.scales[k] * out.scales[k];
        int found = 0;
        for (std::size_t t = 0; t < d.nt; ++t) {
          const std::pair<double, int> x{p[t] + s2 * c[t], static_cast<int>(t)};
          if (found == out.kmax && !(x < best[out.kmax - 1])) continue;
          int j = found < out.kmax ? found++ : out.kmax - 1;
          while (j > 0 && x < best[j - 1]) {
            best[j] = best[j - 1];
            --j;
          }
          best[j] = x;
        }
        int* list = &out.lists[node * per_node + k * out.kmax];
        for (int j = 0; j < out.kmax; ++j) list[j] = best[j].second;
      }
    }
  }
  return out;
}

const NeighbourLists& NeighbourCache::lists(int key, const std::vector<SmootherSpec>& specs,
                                            const runtime::TargetGrid& frame, const Samples& s,
                                            const std::vector<int>& train) {
  auto it = lists_.find(key);
  if (it == lists_.end()) it = lists_.emplace(key, neighbour_lists(specs, frame, s, train)).first;
  return it->second;
}

std::vector<runtime::TargetGrid> smooth_grids(const std::vector<SmootherSpec>& specs,
                                              const runtime::TargetGrid& frame, const Samples& s,
                                              const std::vector<int>& labels, int classes,
                                              const std::vector<int>& train,
                                              const FitSettings& settings, bool aggregate_only,
                                              const NeighbourLists* known) {
  std::vector<runtime::TargetGrid> out(specs.size(), frame);
  for (runtime::TargetGrid& g : out) {
    g.width = classes;
    g.values.assign(g.node_count() * classes, 0.0);
  }
  if (train.empty() || classes < 1) return out;
  const std::size_t nt = train.size();
  std::vector<double> prior(classes, 0.0);
  std::vector<int> label(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    label[t] = labels[train[t]];
    prior[label[t]] += 1.0 / static_cast<double>(nt);
  }
  NeighbourLists local;
  if (known == nullptr) {
    local = neighbour_lists(specs, frame, s, train);
    known = &local;
  }
  const NeighbourLists& near = *known;
  std::vector<int> scale_of(specs.size(), -1);
  for (std::size_t si = 0; si < specs.size(); ++si) {
    if (specs[si].kind != SmootherSpec::Kind::kKnn) continue;
    scale_of[si] = static_cast<int>(
        std::find(near.scales.begin(), near.scales.end(), specs[si].gamma_scale_bh) -
        near.scales.begin());
  }
  // Kernels: the training targets grouped by label (stable), so a class's weight is a sum over a
  // contiguous range; the Gaussian separates as the distance does, exp(-(p + s^2 g) / 2h^2) =
  // exp(-p / 2h^2) exp(-s^2 g / 2h^2), so each factor is computed once per fold.
  std::vector<int> order(nt);
  for (std::size_t t = 0; t < nt; ++t) order[t] = static_cast<int>(t);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return label[x] < label[y]; });
  std::vector<int> sorted(nt);
  for (std::size_t t = 0; t < nt; ++t) sorted[t] = train[order[t]];
  std::vector<std::size_t> label_end(classes, 0);
  for (std::size_t t = 0; t < nt; ++t) label_end[label[order[t]]] = t + 1;
  for (int c = 1; c < classes; ++c) label_end[c] = std::max(label_end[c], label_end[c - 1]);
  const Parts d = distance_parts(frame, points_of(s, sorted));
  // The planar factor depends on the bandwidth only: one per distinct bandwidth.
  std::vector<double> bandwidths;
  std::vector<std::vector<double>> planar_factor;
  std::vector<const std::vector<double>*> kernel_planar(specs.size(), nullptr);
  std::vector<std::vector<double>> kernel_gamma(specs.size());
  for (std::size_t si = 0; si < specs.size(); ++si) {
    const SmootherSpec& sp = specs[si];
    if (sp.kind != SmootherSpec::Kind::kKernel) continue;
    const double inv = -0.5 / (sp.bandwidth_bh * sp.bandwidth_bh);
    const auto known = std::find(bandwidths.begin(), bandwidths.end(), sp.bandwidth_bh);
    if (known == bandwidths.end()) {
      bandwidths.push_back(sp.bandwidth_bh);
      std::vector<double> f(d.planar.size());
      for (std::size_t i = 0; i < d.planar.size(); ++i) f[i] = std::exp(inv * d.planar[i]);
      planar_factor.push_back(std::move(f));
    }
    const double s2 = sp.gamma_scale_bh * sp.gamma_scale_bh;
    kernel_gamma[si].resize(d.chord.size());
    for (std::size_t i = 0; i < d.chord.size(); ++i) {
      kernel_gamma[si][i] = std::exp(inv * s2 * d.chord[i]);
    }
  }
  for (std::size_t si = 0; si < specs.size(); ++si) {
    if (specs[si].kind != SmootherSpec::Kind::kKernel) continue;
    const auto at = std::find(bandwidths.begin(), bandwidths.end(), specs[si].bandwidth_bh);
    kernel_planar[si] = &planar_factor[at - bandwidths.begin()];
  }
  const double a = settings.smoother_pseudo_count;
  const std::size_t per_node = near.scales.size() * near.kmax;
  std::vector<double> share(classes);
  for (int gi = 0; gi < frame.gamma_nodes; ++gi) {
    for (int xy = 0; xy < d.nxy; ++xy) {
      const std::size_t node = static_cast<std::size_t>(gi) * d.nxy + xy;
      for (std::size_t si = 0; si < specs.size(); ++si) {
        const SmootherSpec& sp = specs[si];
        double total = 0.0;
        bool pooled = false;
        if (sp.kind == SmootherSpec::Kind::kKnn) {
          std::fill(share.begin(), share.end(), 0.0);
          const int k = std::min(sp.k, near.kmax);
          const int* list = &near.lists[node * per_node + scale_of[si] * near.kmax];
          for (int j = 0; j < k; ++j) share[label[list[j]]] += 1.0;
          total = k;
        } else {
          const double* wp = &(*kernel_planar[si])[static_cast<std::size_t>(xy) * nt];
          const double* wg = &kernel_gamma[si][static_cast<std::size_t>(gi) * nt];
          double sum_w2 = 0.0;
          std::size_t from = 0;
          for (int cl = 0; cl < classes; ++cl) {
            // Two running sums per quantity (independent additions overlap in the pipeline).
            double w0 = 0.0, w1 = 0.0, q0 = 0.0, q1 = 0.0;
            std::size_t t = from;
            for (; t + 1 < label_end[cl]; t += 2) {
              const double a0 = wp[t] * wg[t];
              const double a1 = wp[t + 1] * wg[t + 1];
              w0 += a0;
              w1 += a1;
              q0 += a0 * a0;
              q1 += a1 * a1;
            }
            if (t < label_end[cl]) {
              const double a0 = wp[t] * wg[t];
              w0 += a0;
              q0 += a0 * a0;
            }
            share[cl] = w0 + w1;
            total += share[cl];
            sum_w2 += q0 + q1;
            from = label_end[cl];
          }
          const double effective = sum_w2 > 0.0 ? total * total / sum_w2 : 0.0;
          pooled = aggregate_only && effective < settings.min_aggregate_count;
        }
        runtime::TargetGrid& g = out[si];
        for (int cl = 0; cl < classes; ++cl) {
          const double v = pooled ? prior[cl] : (share[cl] + a * prior[cl]) / (total + a);
          g.values[node * classes + cl] = quantise(v, settings.grid_unit);
        }
      }
    }
  }
  return out;
}

runtime::TargetGrid first_class(const runtime::TargetGrid& shares) {
  runtime::TargetGrid g = shares;
  g.width = 1;
  g.values.resize(shares.node_count());
  for (std::size_t n = 0; n < shares.node_count(); ++n) {
    g.values[n] = shares.values[n * shares.width];
  }
  return g;
}

}  // namespace holostep::model
