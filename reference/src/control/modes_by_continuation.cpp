// Open-loop modes named by continuation from the uncoupled subsystems (see the header).

#include "walters/control/modes_by_continuation.hpp"

#include "walters/error.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace walters::control {

namespace {

constexpr const char* modes_ref = "open-loop modes";

void check_modes_input(const Eigen::MatrixXd& a, const std::vector<StateGroup>& groups) {
  if (a.rows() == 0 || a.rows() != a.cols())
    throw walters::domain_error(modes_ref, "matrix A must be square and non-empty, got " + std::to_string(a.rows()) +
                                               "x" + std::to_string(a.cols()));
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (!std::isfinite(a(i, j)))
        throw walters::domain_error(modes_ref, "A(" + std::to_string(i) + "," + std::to_string(j) +
                                                   ") must be finite, got " + walters::format_value(a(i, j)));
  std::vector<int> seen(static_cast<std::size_t>(a.rows()), 0);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& grp = groups[g];
    const std::string name = "groups[" + std::to_string(g) + "]";
    if (grp.states.empty()) throw walters::domain_error(modes_ref, name + ".states must be non-empty, got none");
    for (const int s : grp.states) {
      if (s < 0 || s >= a.rows())
        throw walters::domain_error(modes_ref, name + ".states entries must be in [0, " + std::to_string(a.rows() - 1) +
                                                   "], got " + std::to_string(s));
      if (seen[static_cast<std::size_t>(s)]++)
        throw walters::domain_error(modes_ref, name + ".states: state " + std::to_string(s) +
                                                   " must belong to one group only, got it twice");
    }
    const std::size_t need = (grp.states.size() + 1) / 2;
    if (grp.mode_names.size() < need)
      throw walters::domain_error(modes_ref, name + ".mode_names must hold at least " + std::to_string(need) +
                                                 " names (one per two states), got " +
                                                 std::to_string(grp.mode_names.size()));
    for (const auto& n : grp.mode_names)
      if (n.empty()) throw walters::domain_error(modes_ref, name + ".mode_names entries must be non-empty, got \"\"");
  }
  for (std::size_t s = 0; s < seen.size(); ++s)
    if (!seen[s])
      throw walters::domain_error(modes_ref, "groups must cover every state, got none holding state " + std::to_string(s));
}

bool is_real(std::complex<double> z) { return std::abs(z.imag()) <= 1e-14 * std::abs(z); }

// Sorted by |lambda|, then imaginary part (a conjugate pair adjacent, lower first).
std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::MatrixXd& m) {
  const Eigen::VectorXcd ev = m.eigenvalues();
  for (Eigen::Index i = 0; i < ev.size(); ++i)
    if (!std::isfinite(std::abs(ev(i))))
      throw walters::domain_error(modes_ref, "the eigenvalues of A must be finite (its entries overflow them), got " +
                                                 walters::format_value(std::abs(ev(i))));
  std::vector<std::complex<double>> v(ev.data(), ev.data() + ev.size());
  std::sort(v.begin(), v.end(), [](auto x, auto y) {
    return std::abs(x) != std::abs(y) ? std::abs(x) < std::abs(y) : x.imag() < y.imag();
  });
  return v;
}

// The assignment of `next` to `cur` of least total squared distance (every permutation for
// n <= 7, else greedy nearest).
std::vector<int> assign(const std::vector<std::complex<double>>& cur, const std::vector<std::complex<double>>& next) {
  const int n = static_cast<int>(cur.size());
  std::vector<int> best(static_cast<std::size_t>(n));
  std::iota(best.begin(), best.end(), 0);
  if (n <= 7) {
    std::vector<double> d(static_cast<std::size_t>(n * n));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) d[static_cast<std::size_t>(i * n + j)] = std::norm(cur[static_cast<std::size_t>(i)] - next[static_cast<std::size_t>(j)]);
    std::vector<int> p = best;
    double best_cost = std::numeric_limits<double>::infinity();
    do {
      double c = 0.0;
      for (int i = 0; i < n && c < best_cost; ++i) c += d[static_cast<std::size_t>(i * n + p[static_cast<std::size_t>(i)])];
      if (c < best_cost) {
        best_cost = c;
        best = p;
      }
    } while (std::next_permutation(p.begin(), p.end()));
    return best;
  }
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  for (int i = 0; i < n; ++i) {
    int jb = -1;
    for (int j = 0; j < n; ++j)
      if (!used[static_cast<std::size_t>(j)] &&
          (jb < 0 || std::abs(cur[static_cast<std::size_t>(i)] - next[static_cast<std::size_t>(j)]) <
                         std::abs(cur[static_cast<std::size_t>(i)] - next[static_cast<std::size_t>(jb)])))
        jb = j;
    used[static_cast<std::size_t>(jb)] = true;
    best[static_cast<std::size_t>(i)] = jb;
  }
  return best;
}

} // namespace

std::vector<NamedMode> modes_by_continuation(const Eigen::MatrixXd& a, const std::vector<StateGroup>& groups) {
  check_modes_input(a, groups);
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd a0 = Eigen::MatrixXd::Zero(n, n);
  for (const auto& g : groups)
    for (const int i : g.states)
      for (const int j : g.states) a0(i, j) = a(i, j);

  // Names at s = 0: each group's eigenvalues two at a time, a conjugate pair kept together.
  std::vector<std::string> names;
  std::vector<std::complex<double>> cur;
  std::vector<int> label;
  for (const auto& g : groups) {
    const auto k = static_cast<Eigen::Index>(g.states.size());
    Eigen::MatrixXd block(k, k);
    for (Eigen::Index i = 0; i < k; ++i)
      for (Eigen::Index j = 0; j < k; ++j) block(i, j) = a(g.states[static_cast<std::size_t>(i)], g.states[static_cast<std::size_t>(j)]);
    const auto ev = sorted_eigenvalues(block);
    const int first = static_cast<int>(names.size());
    names.insert(names.end(), g.mode_names.begin(), g.mode_names.end());
    std::size_t pos = 0;
    for (std::size_t i = 0; i < ev.size(); ++i) {
      const bool pair = !is_real(ev[i]) && i + 1 < ev.size() && std::abs(ev[i + 1] - std::conj(ev[i])) <= 1e-12 * std::abs(ev[i]);
      const int slot = first + static_cast<int>(pair ? (pos + 1) / 2 : pos / 2);
      cur.push_back(ev[i]);
      label.push_back(slot);
      if (pair) {
        cur.push_back(ev[i + 1]);
        label.push_back(slot);
        ++i;
        pos += 2;
      } else {
        pos += 1;
      }
    }
  }

  // Continuation s: 0 -> 1.
  const Eigen::MatrixXd coupling = a - a0;
  double s = 0.0, h = 1.0 / 16.0;
  constexpr double h_min = 1e-9, h_max = 1.0 / 8.0;
  // Eigenvalues closer than this are one (defective or repeated) point: no step separates them.
  double scale = std::numeric_limits<double>::min();
  for (const auto& z : cur) scale = std::max(scale, std::abs(z));
  for (int iteration = 0; s < 1.0; ++iteration) {
    const double s2 = std::min(1.0, s + h);
    const auto next = sorted_eigenvalues(a0 + s2 * coupling);
    const auto p = assign(cur, next);
    bool clear = true;
    for (std::size_t i = 0; i < cur.size() && clear; ++i) {
      double sep = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < cur.size(); ++k)
        if (k != i && label[k] != label[i] && std::abs(cur[k] - cur[i]) > 1e-8 * scale)
          sep = std::min(sep, std::abs(cur[k] - cur[i]));
      clear = std::abs(next[static_cast<std::size_t>(p[i])] - cur[i]) < sep / 3.0;
    }
    if (!clear && h > h_min && iteration < 20000) {
      h /= 2.0;
      continue;
    }
    std::vector<std::complex<double>> moved(cur.size());
    for (std::size_t i = 0; i < cur.size(); ++i) moved[i] = next[static_cast<std::size_t>(p[i])];
    cur = moved;
    for (const auto& z : cur) scale = std::max(scale, std::abs(z));
    s = s2;
    h = std::min(2.0 * h, h_max);
  }

  // Modes at s = 1: conjugate pairs and single real roots.
  std::vector<NamedMode> modes;
  std::vector<bool> used(cur.size(), false);
  for (std::size_t i = 0; i < cur.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    NamedMode m;
    if (is_real(cur[i])) {
      const std::complex<double> z(cur[i].real(), 0.0);
      m.name = names[static_cast<std::size_t>(label[i])] + (z.real() > 0.0 ? "_divergence" : "_subsidence");
      m.poles = {z};
    } else {
      std::size_t jb = i;
      for (std::size_t j = 0; j < cur.size(); ++j)
        if (!used[j] && !is_real(cur[j]) && (cur[j].imag() > 0) != (cur[i].imag() > 0) &&
            (jb == i || std::abs(cur[j] - std::conj(cur[i])) < std::abs(cur[jb] - std::conj(cur[i]))))
          jb = j;
      if (jb == i) { // no partner (cannot happen for a real A): report the root alone
        m.name = names[static_cast<std::size_t>(label[i])];
        m.poles = {cur[i]};
      } else {
        used[jb] = true;
        const bool upper_i = cur[i].imag() > 0;
        const std::size_t up = upper_i ? i : jb, lo = upper_i ? jb : i;
        const double re = 0.5 * (cur[up].real() + cur[lo].real()), im = 0.5 * (cur[up].imag() - cur[lo].imag());
        m.poles = {{re, im}, {re, -im}};
        const int l1 = std::min(label[up], label[lo]), l2 = std::max(label[up], label[lo]);
        m.name = names[static_cast<std::size_t>(l1)] + (l1 == l2 ? "" : "+" + names[static_cast<std::size_t>(l2)]);
      }
    }
    const std::complex<double> z = m.poles.front();
    m.omega_rad_s = std::abs(z);
    m.damping = m.omega_rad_s > 0.0 ? -z.real() / m.omega_rad_s : 0.0;
    m.stable = z.real() < 0.0;
    modes.push_back(m);
  }
  std::stable_sort(modes.begin(), modes.end(), [](const NamedMode& x, const NamedMode& y) { return x.omega_rad_s < y.omega_rad_s; });
  std::map<std::string, int> count, seen;
  for (const auto& m : modes) ++count[m.name];
  for (auto& m : modes)
    if (count[m.name] > 1) m.name += "_" + std::to_string(++seen[m.name]);
  return modes;
}

} // namespace walters::control
