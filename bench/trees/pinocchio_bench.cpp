// Pinocchio's side of the tree benchmark (bench/benches/trees.rs is the Rust side).
//
// For each robot: the URDF with a free-flyer root (pinocchio::urdf::buildModel with
// JointModelFreeFlyer), reduced by buildReducedModel to the joints on the paths from the base
// to the four tips (every other joint locked at 0, as scripts/pinocchio-check/check.py and the
// `robot!` macro do), 256 configurations, and three timings:
//   limbs    computeJointJacobians(model, data, q), then for each tip frame
//            updateFramePlacement + getFrameJacobian(LOCAL_WORLD_ALIGNED)
//   com_jac  jacobianCenterOfMass(model, data, q)
//   gravity  computeGeneralizedGravity(model, data, q)
// Each timing: ROUNDS rounds of REPS passes over the 256 configurations; a pass's time / 256
// is one ns-per-call sample, a round's value is the median of its passes, and the result is
// the best (lowest) round. steady_clock throughout.
//
// The configurations are the Rust bench's: joint values are drawn from a SplitMix64 stream
// keyed by (joint name, sample index), so they do not depend on either side's joint order,
// and the base pose from a stream keyed by the sample index (Shoemake's uniform rotation,
// translation in [-2, 2]^3). The printed checksums (sums of all entries over all
// configurations, which no column permutation changes) must equal the Rust bench's.
//
// Usage: pinocchio_bench <dir with the URDFs> [rounds] [reps]

#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/model.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

namespace {

constexpr int N_CONF = 256;
constexpr std::uint64_t SEED = 20240607;

// SplitMix64, as in bench/benches/trees.rs.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    s += 0x9E3779B97F4A7C15ull;
    return mix(s);
  }
  double unit() { return double(next() >> 11) / double(std::uint64_t(1) << 53); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
};
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}
// Joint `name`'s value in sample `k`, uniform in [lo, hi].
double joint_value(const std::string& name, int k, double lo, double hi) {
  Rng r{fnv1a(name) ^ mix(SEED + std::uint64_t(k))};
  return r.uniform(lo, hi);
}

struct Spec {
  const char* name;
  const char* urdf;
  std::vector<std::string> tips;
};

template <class F>
double time_ns(F&& f, int rounds, int reps) {
  using clk = std::chrono::steady_clock;
  for (int i = 0; i < N_CONF; ++i) f(i);  // warm up
  double best = 1e300;
  std::vector<double> per(reps);
  for (int r = 0; r < rounds; ++r) {
    for (int p = 0; p < reps; ++p) {
      auto t0 = clk::now();
      for (int i = 0; i < N_CONF; ++i) f(i);
      auto t1 = clk::now();
      per[p] = std::chrono::duration<double, std::nano>(t1 - t0).count() / N_CONF;
    }
    std::nth_element(per.begin(), per.begin() + reps / 2, per.end());
    best = std::min(best, per[reps / 2]);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <urdf dir> [rounds] [reps]\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 7;
  const int reps = argc > 3 ? std::atoi(argv[3]) : 101;

  const std::vector<Spec> robots = {
      {"solo12", "solo12.urdf", {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}},
      {"anymal_b", "anymal_b.urdf", {"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"}},
      {"go1", "go1.urdf", {"FR_foot", "FL_foot", "RR_foot", "RL_foot"}},
      {"talos", "talos_reduced.urdf",
       {"left_sole_link", "right_sole_link", "gripper_left_base_link", "gripper_right_base_link"}},
      {"g1_29dof", "g1_29dof.urdf",
       {"left_ankle_roll_link", "right_ankle_roll_link", "left_rubber_hand", "right_rubber_hand"}},
  };

  std::printf("# pinocchio %s, %d configurations, best of %d rounds of the median of %d passes\n",
              PINOCCHIO_VERSION, N_CONF, rounds, reps);
  for (const Spec& s : robots) {
    pinocchio::Model full;
    pinocchio::urdf::buildModel(dir + "/" + s.urdf, pinocchio::JointModelFreeFlyer(), full);

    // Keep the joints on the tips' paths to the root (and the free flyer); lock the rest at 0.
    std::set<pinocchio::JointIndex> keep;
    for (const auto& t : s.tips) {
      if (!full.existFrame(t, pinocchio::BODY)) {
        std::fprintf(stderr, "%s: no frame %s\n", s.name, t.c_str());
        return 1;
      }
      for (pinocchio::JointIndex j = full.frames[full.getFrameId(t, pinocchio::BODY)].parentJoint; j > 0;
           j = full.parents[j])
        keep.insert(j);
    }
    std::vector<pinocchio::JointIndex> lock;
    for (pinocchio::JointIndex j = 2; j < pinocchio::JointIndex(full.njoints); ++j)
      if (!keep.count(j)) lock.push_back(j);
    // neutral() is 0 for revolute/prismatic and (cos, sin) = (1, 0) for continuous: every lock at 0.
    const Eigen::VectorXd q0 = pinocchio::neutral(full);
    pinocchio::Model model = lock.empty() ? full : pinocchio::buildReducedModel(full, lock, q0);
    pinocchio::Data data(model);

    std::vector<pinocchio::FrameIndex> fids;
    for (const auto& t : s.tips) fids.push_back(model.getFrameId(t, pinocchio::BODY));

    // The configurations.
    std::vector<Eigen::VectorXd> qs(N_CONF);
    for (int k = 0; k < N_CONF; ++k) {
      Eigen::VectorXd q = pinocchio::neutral(model);
      Rng r{mix(SEED + std::uint64_t(k)) ^ 0xBA5EBA5EBA5EBA5Eull};
      const double u1 = r.unit(), u2 = r.uniform(0.0, 2.0 * M_PI), u3 = r.uniform(0.0, 2.0 * M_PI);
      const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
      const double x = a * std::sin(u2), y = a * std::cos(u2), z = b * std::sin(u3), w = b * std::cos(u3);
      const double px = r.uniform(-2.0, 2.0), py = r.uniform(-2.0, 2.0), pz = r.uniform(-2.0, 2.0);
      q.head<7>() << px, py, pz, x, y, z, w;  // free flyer: translation, quaternion (x y z w)
      for (pinocchio::JointIndex j = 2; j < pinocchio::JointIndex(model.njoints); ++j) {
        const auto& jm = model.joints[j];
        const int iq = jm.idx_q();
        if (jm.nq() == 1) {
          double lo = model.lowerPositionLimit[iq], hi = model.upperPositionLimit[iq];
          if (!std::isfinite(lo) || !std::isfinite(hi) || hi - lo > 1e10) lo = -M_PI, hi = M_PI;
          q[iq] = joint_value(model.names[j], k, lo, hi);
        } else if (jm.nq() == 2) {  // continuous
          const double v = joint_value(model.names[j], k, -M_PI, M_PI);
          q[iq] = std::cos(v), q[iq + 1] = std::sin(v);
        } else {
          std::fprintf(stderr, "%s: joint %s has nq %d\n", s.name, model.names[j].c_str(), jm.nq());
          return 1;
        }
      }
      qs[k] = q;
    }

    // Zeroed once: getFrameJacobian writes only the tip's supporting columns, the rest stay 0.
    std::vector<pinocchio::Data::Matrix6x> J(fids.size(), pinocchio::Data::Matrix6x::Zero(6, model.nv));
    auto limbs = [&](int i) {
      pinocchio::computeJointJacobians(model, data, qs[i]);
      for (std::size_t f = 0; f < fids.size(); ++f) {
        pinocchio::updateFramePlacement(model, data, fids[f]);
        pinocchio::getFrameJacobian(model, data, fids[f], pinocchio::LOCAL_WORLD_ALIGNED, J[f]);
      }
    };
    auto com_jac = [&](int i) { pinocchio::jacobianCenterOfMass(model, data, qs[i]); };
    auto gravity = [&](int i) { pinocchio::computeGeneralizedGravity(model, data, qs[i]); };

    // Checksums: sums of all entries over all configurations.
    double c_limbs = 0, c_com = 0, c_g = 0;
    for (int i = 0; i < N_CONF; ++i) {
      limbs(i);
      for (auto& m : J) c_limbs += m.sum();
      com_jac(i);
      c_com += data.Jcom.sum();
      gravity(i);
      c_g += data.g.sum();
    }

    const double t_limbs = time_ns(limbs, rounds, reps);
    const double t_com = time_ns(com_jac, rounds, reps);
    const double t_g = time_ns(gravity, rounds, reps);
    std::printf("%-9s limbs   %9.1f ns   (nv %d, %zu joints locked, checksum % .12e)\n", s.name, t_limbs,
                model.nv, lock.size(), c_limbs);
    std::printf("%-9s com_jac %9.1f ns   (checksum % .12e)\n", s.name, t_com, c_com);
    std::printf("%-9s gravity %9.1f ns   (checksum % .12e)\n", s.name, t_g, c_g);
    std::fflush(stdout);
  }
  return 0;
}
