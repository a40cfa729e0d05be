// Timing of Pinocchio's CRBA, RNEA (nonLinearEffects), ABA and CRBA + Cholesky on the
// AIAUV chain, as the C++ reference of tests/bench_vs_pinocchio.py.
//
// The chain is not hard-coded here: the Python driver writes it (from aiauv_pinocchio.py,
// i.e. the tables of dynamics/README.md) into a small text file, and this program also
// prints M, the bias and the ABA acceleration at one given state so the driver can check that
// the C++ model is the very model the Python oracle uses.
//
// Input file (whitespace separated):
//   gravity gx gy gz
//   body m cx cy cz Ixx Ixy Ixz Iyy Iyz Izz          (9 lines; rotational inertia at CoM)
//   joint axis px py pz                              (8 lines; axis "z" or "y")
//   check_q q0 .. q14
//   check_v v0 .. v13
// Output: one JSON object on stdout.
//
// Built at run time by the driver: g++ -O3 -DNDEBUG, header-only Pinocchio (the cmeel
// prefix of the `pin` wheel) and Eigen (the `cmeel-eigen` wheel).

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/cholesky.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace pin = pinocchio;

namespace {

pin::Model read_model(std::istream &in, Eigen::VectorXd &check_q, Eigen::VectorXd &check_v) {
  pin::Model model;
  std::string key;
  std::vector<pin::Inertia> bodies;
  std::vector<std::pair<std::string, Eigen::Vector3d>> joints;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  std::vector<double> q, v;
  while (in >> key) {
    if (key == "gravity") {
      in >> gravity[0] >> gravity[1] >> gravity[2];
    } else if (key == "body") {
      double m;
      Eigen::Vector3d c;
      double ixx, ixy, ixz, iyy, iyz, izz;
      in >> m >> c[0] >> c[1] >> c[2] >> ixx >> ixy >> ixz >> iyy >> iyz >> izz;
      Eigen::Matrix3d inertia;
      inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
      bodies.emplace_back(m, c, inertia);
    } else if (key == "joint") {
      std::string axis;
      Eigen::Vector3d p;
      in >> axis >> p[0] >> p[1] >> p[2];
      joints.emplace_back(axis, p);
    } else if (key == "check_q") {
      q.resize(15);
      for (double &x : q) in >> x;
    } else if (key == "check_v") {
      v.resize(14);
      for (double &x : v) in >> x;
    } else {
      throw std::runtime_error("unknown key " + key);
    }
  }
  if (bodies.size() != joints.size() + 1 || q.size() != 15 || v.size() != 14)
    throw std::runtime_error("incomplete model file");

  pin::JointIndex parent =
      model.addJoint(0, pin::JointModelFreeFlyer(), pin::SE3::Identity(), "base");
  model.appendBodyToJoint(parent, bodies[0], pin::SE3::Identity());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const pin::SE3 placement(Eigen::Matrix3d::Identity(), joints[j].second);
    const std::string name = "joint" + std::to_string(j + 1);
    if (joints[j].first == "z")
      parent = model.addJoint(parent, pin::JointModelRZ(), placement, name);
    else if (joints[j].first == "y")
      parent = model.addJoint(parent, pin::JointModelRY(), placement, name);
    else
      throw std::runtime_error("joint axis must be z or y");
    model.appendBodyToJoint(parent, bodies[j + 1], pin::SE3::Identity());
  }
  model.gravity = pin::Motion(gravity, Eigen::Vector3d::Zero());
  check_q = Eigen::Map<Eigen::VectorXd>(q.data(), 15);
  check_v = Eigen::Map<Eigen::VectorXd>(v.data(), 14);
  return model;
}

// Median over `reps` batches of the mean time per call in a batch of `batch` calls, in ns.
template <typename F> double median_ns(F &&f, int batch, int reps) {
  for (int i = 0; i < batch; ++i) f(i);  // warm-up
  std::vector<double> per_call;
  per_call.reserve(reps);
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < batch; ++i) f(i);
    const auto t1 = std::chrono::steady_clock::now();
    per_call.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / batch);
  }
  std::nth_element(per_call.begin(), per_call.begin() + reps / 2, per_call.end());
  return per_call[reps / 2];
}

void print_vector(const char *name, const Eigen::VectorXd &x) {
  std::printf("\"%s\": [", name);
  for (Eigen::Index i = 0; i < x.size(); ++i) std::printf("%s%.17g", i ? ", " : "", x[i]);
  std::printf("]");
}

}  // namespace

int main(int argc, char **argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s MODEL_FILE\n", argv[0]);
    return 2;
  }
  try {
    std::ifstream in(argv[1]);
    Eigen::VectorXd check_q, check_v;
    const pin::Model model = read_model(in, check_q, check_v);
    pin::Data data(model);

    // The model check: M (symmetrised), bias and ABA acceleration for zero torque.
    Eigen::MatrixXd m = pin::crba(model, data, check_q);
    m.triangularView<Eigen::StrictlyLower>() = m.transpose().triangularView<Eigen::StrictlyLower>();
    const Eigen::VectorXd nle = pin::nonLinearEffects(model, data, check_q, check_v);
    const Eigen::VectorXd ddq =
        pin::aba(model, data, check_q, check_v, Eigen::VectorXd::Zero(model.nv));

    // Random states, cycled through so the timing is not of one cached configuration.
    constexpr int kStates = 64;
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<Eigen::VectorXd> qs, vs, taus;
    for (int k = 0; k < kStates; ++k) {
      Eigen::VectorXd q(model.nq), v(model.nv), tau(model.nv);
      for (int i = 0; i < model.nq; ++i) q[i] = 3.0 * unit(rng);
      q.segment<4>(3).normalize();
      for (int i = 0; i < model.nv; ++i) v[i] = unit(rng), tau[i] = 10.0 * unit(rng);
      qs.push_back(q), vs.push_back(v), taus.push_back(tau);
    }
    const int batch = 2000, reps = 201;
    double sink = 0.0;
    const double t_crba = median_ns(
        [&](int i) { sink += pin::crba(model, data, qs[i % kStates])(0, 5); }, batch, reps);
    const double t_rnea = median_ns(
        [&](int i) {
          sink += pin::nonLinearEffects(model, data, qs[i % kStates], vs[i % kStates])[3];
        },
        batch, reps);
    const double t_aba = median_ns(
        [&](int i) {
          const int k = i % kStates;
          sink += pin::aba(model, data, qs[k], vs[k], taus[k])[3];
        },
        batch, reps);
    const double t_crba_chol = median_ns(
        [&](int i) {
          pin::crba(model, data, qs[i % kStates]);
          sink += pin::cholesky::decompose(model, data)(0, 0);
        },
        batch, reps);

    std::printf("{");
    std::printf("\"timings_ns\": {\"crba\": %.3f, \"rnea\": %.3f, \"aba\": %.3f, "
                "\"crba_cholesky\": %.3f}, ",
                t_crba, t_rnea, t_aba, t_crba_chol);
    std::printf("\"M\": [");
    for (int r = 0; r < m.rows(); ++r) {
      std::printf("%s[", r ? ", " : "");
      for (int c = 0; c < m.cols(); ++c) std::printf("%s%.17g", c ? ", " : "", m(r, c));
      std::printf("]");
    }
    std::printf("], ");
    print_vector("bias", nle);
    std::printf(", ");
    print_vector("aba_ddq", ddq);
    std::printf(", \"sink\": %.6g}\n", sink);
    return 0;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "pinocchio_bench: %s\n", e.what());
    return 1;
  }
}
