// MuJoCo 2.2.2, loading an MJCF written from eom's model of the robot (the
// same bodies, joints and inertias; massless welded frames fused, as MuJoCo's
// URDF import does). Each quantity runs the stages MuJoCo needs for it and no
// others (no collision, no constraint solver). MuJoCo's free joint velocity is
// (linear in the world frame, angular in the body frame).
#include "peers/peer.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>

namespace eom::bench {
namespace {

// MuJoCo refuses tensors that are not positive definite (published URDFs have
// rank-one placeholders): principal axes with moments of at least 1e-12, and
// balanceinertia for the triangle inequality. Returns whether it changed them.
bool write_inertial(std::ostringstream& xml, const Model& model, int i) {
  Eigen::SelfAdjointEigenSolver<Mat3<double>> eigen(model.link_inertia[i]);
  Mat3<double> axes = eigen.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  const Vec3<double> moments = eigen.eigenvalues().cwiseMax(1e-12);
  const Eigen::Quaterniond r(axes);
  xml << "<inertial pos=\"" << model.link_com[i].transpose() << "\" mass=\"" << model.link_mass[i] << "\" quat=\""
      << r.w() << " " << r.x() << " " << r.y() << " " << r.z() << "\" diaginertia=\"" << moments.transpose() << "\"/>\n";
  const Vec3<double>& m = moments;
  return (m - eigen.eigenvalues()).cwiseAbs().maxCoeff() > 1e-15 || m[0] + m[1] < m[2] || m[0] + m[2] < m[1] ||
         m[1] + m[2] < m[0];
}

void write_body(std::ostringstream& xml, const Model& model, int i, bool& changed) {
  const Transform<double>& X = model.joint_placement[i];
  const Eigen::Quaterniond r(X.R);
  xml.precision(17);
  xml << "<body name=\"" << model.link_name[i] << "\" pos=\"" << X.p.transpose() << "\" quat=\"" << r.w() << " "
      << r.x() << " " << r.y() << " " << r.z() << "\">\n";
  const std::string joint = "j_" + model.link_name[i];
  switch (model.joint_type[i]) {
    case JointType::kRevolute:
      xml << "<joint name=\"" << joint << "\" type=\"hinge\" axis=\"" << model.joint_axis[i].transpose() << "\"/>\n";
      break;
    case JointType::kPrismatic:
      xml << "<joint name=\"" << joint << "\" type=\"slide\" axis=\"" << model.joint_axis[i].transpose() << "\"/>\n";
      break;
    case JointType::kFree: xml << "<freejoint name=\"" << joint << "\"/>\n"; break;
    case JointType::kFixed: break;
  }
  if (model.link_mass[i] > 0) changed = write_inertial(xml, model, i) || changed;
  for (int c = i + 1; c < model.nlink; ++c) {
    if (model.link_parent[c] == i) write_body(xml, model, c, changed);
  }
  xml << "</body>\n";
}

std::string mjcf(const Model& model, bool& changed) {
  std::ostringstream xml;
  xml.precision(17);
  xml << "<mujoco model=\"" << (model.name.empty() ? "robot" : model.name) << "\">\n"
      << "<compiler angle=\"radian\" fusestatic=\"true\" balanceinertia=\"true\" boundmass=\"1e-9\" "
         "boundinertia=\"1e-12\"/>\n"
      << "<option gravity=\"" << model.gravity.transpose() << "\"/>\n<worldbody>\n";
  for (int i = 0; i < model.nlink; ++i) {
    if (model.link_parent[i] < 0) write_body(xml, model, i, changed);
  }
  xml << "</worldbody>\n</mujoco>\n";
  return xml.str();
}

class MujocoPeer : public Peer {
 public:
  MujocoPeer(const Model& model, const State& s) : nv_(model.nv) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() / ("eom_bench_" + model.name + "_" + std::to_string(::getpid()) + ".xml");
    bool changed = false;
    std::ofstream(file) << mjcf(model, changed);
    if (changed) inexact_ = "MuJoCo needs positive definite inertias: degenerate ones were regularised";
    char error[1000] = "";
    m_ = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
    std::filesystem::remove(file);
    if (m_ == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error);
    m_nogravity_ = mj_copyModel(nullptr, m_);
    m_nogravity_->opt.gravity[0] = m_nogravity_->opt.gravity[1] = m_nogravity_->opt.gravity[2] = 0;
    d_ = mj_makeData(m_);
    d_rest_ = mj_makeData(m_);
    if (m_->nv != nv_) throw std::runtime_error("MuJoCo: nv differs");

    // eom velocity k -> MuJoCo dof; eom q -> qpos; T maps eom v to MuJoCo qvel
    std::vector<int> index(nv_, -1);
    Eigen::MatrixXd T = Eigen::MatrixXd::Identity(nv_, nv_);
    std::vector<std::pair<int, Mat3<double>>> rotation_blocks;  // (first velocity, R_WB) of free joints
    Data data(model);
    compute_forward_kinematics(model, data, s.q);
    for (int i = 0; i < model.nlink; ++i) {
      if (model.joint_type[i] == JointType::kFixed) continue;
      const int id = mj_name2id(m_, mjOBJ_JOINT, ("j_" + model.link_name[i]).c_str());
      const int dof = m_->jnt_dofadr[id], qadr = m_->jnt_qposadr[id];
      const int q0 = model.joint_q_index[i], v0 = model.joint_v_index[i];
      if (model.joint_type[i] == JointType::kFree) {
        // MuJoCo's free qpos is the body's pose in the world, quaternion w x y z
        const Eigen::Quaterniond r(data.link_R_WL[i]);
        for (int k = 0; k < 3; ++k) d_->qpos[qadr + k] = data.link_p_WL[i][k];
        d_->qpos[qadr + 3] = r.w(), d_->qpos[qadr + 4] = r.x(), d_->qpos[qadr + 5] = r.y(), d_->qpos[qadr + 6] = r.z();
        for (int k = 0; k < 6; ++k) index[v0 + k] = dof + k;
        rotation_blocks.push_back({v0, data.link_R_WL[i]});
      } else {
        d_->qpos[qadr] = s.q[q0];
        index[v0] = dof;
      }
    }
    Eigen::MatrixXd P = Eigen::MatrixXd::Zero(nv_, nv_);  // qvel = P T v
    for (int k = 0; k < nv_; ++k) P(index[k], k) = 1;
    for (const auto& [v0, R] : rotation_blocks) T.block<3, 3>(v0, v0) = R;
    M_ = P * T;  // MuJoCo qvel = M_ v; generalized forces: tau_eom = M_^T f
    const Eigen::VectorXd qvel = M_ * s.v, qacc = M_ * s.a;
    // tau_eom = M_^T f  =>  f = M_^-T tau_eom
    const Eigen::VectorXd f = M_.transpose().fullPivLu().solve(s.tau);
    f_ = f;
    fixed_base_ = rotation_blocks.empty();
    for (int k = 0; k < nv_; ++k) {
      d_->qvel[k] = qvel[k];
      d_->qacc[k] = qacc[k];
      d_->qfrc_applied[k] = f[k];
    }
    mju_copy(d_rest_->qpos, d_->qpos, m_->nq);
    out_.resize(nv_);
    for (int i = 0; i < model.nlink; ++i) {
      if (model.link_mass[i] == 0 && model.joint_type[i] != JointType::kFixed) {
        inexact_ = "MuJoCo gives massless moving links a minimum mass";
      }
    }
    // MuJoCo's free-joint linear velocity is in the world frame, so its
    // velocity basis turns with the base: bias forces differ by D w, where
    // w = T^-1 Tdot v = (w_base x v_base, 0) on each free joint
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, s.q);
    w_ = Eigen::VectorXd::Zero(nv_);
    for (const auto& [v0, R] : rotation_blocks) {
      w_.segment<3>(v0) = Vec3<double>(s.v.segment<3>(v0 + 3)).cross(Vec3<double>(s.v.segment<3>(v0)));
    }
    Dw_ = D * w_;
  }
  ~MujocoPeer() override {
    mj_deleteData(d_);
    mj_deleteData(d_rest_);
    mj_deleteModel(m_nogravity_);
    mj_deleteModel(m_);
  }

  std::string name() const override { return "MuJoCo"; }
  bool has(Quantity k) const override { return k != Quantity::kCoriolisMatrix; }
  std::string inexact_reason() const override { return inexact_; }

  void run(Quantity k) override {
    switch (k) {
      case Quantity::kMassMatrix:
        mj_kinematics(m_, d_);
        mj_comPos(m_, d_);
        mj_crb(m_, d_);
        break;
      case Quantity::kGravity:  // bias forces at rest
        mj_kinematics(m_, d_rest_);
        mj_comPos(m_, d_rest_);
        mj_comVel(m_, d_rest_);
        mj_rne(m_, d_rest_, 0, out_.data());
        break;
      case Quantity::kCoriolisVector:  // bias forces without gravity
        mj_kinematics(m_nogravity_, d_);
        mj_comPos(m_nogravity_, d_);
        mj_comVel(m_nogravity_, d_);
        mj_rne(m_nogravity_, d_, 0, out_.data());
        break;
      case Quantity::kInverseDynamics:
        mj_kinematics(m_, d_);
        mj_comPos(m_, d_);
        mj_comVel(m_, d_);
        mj_rne(m_, d_, 1, out_.data());
        break;
      case Quantity::kForwardDynamics:  // M qacc = f - bias, through MuJoCo's sparse LDL
        mj_kinematics(m_, d_);
        mj_comPos(m_, d_);
        mj_crb(m_, d_);
        mj_factorM(m_, d_);
        mj_comVel(m_, d_);
        mj_rne(m_, d_, 0, d_->qfrc_bias);
        for (int j = 0; j < nv_; ++j) out_[j] = d_->qfrc_applied[j] - d_->qfrc_bias[j];
        mj_solveM(m_, d_, out_.data(), out_.data(), 1);
        break;
      case Quantity::kCoriolisMatrix: break;
    }
  }

  // one step's transition matrix A by centred differences (no actuators, no sensors: B, C, D stay empty)
  void transition(Eigen::MatrixXd& A) {
    mju_copy(d_->qfrc_applied, f_.data(), nv_);
    mjd_transitionFD(m_, d_, 1e-6, 1, A.data(), nullptr, nullptr, nullptr);
  }
  const Eigen::MatrixXd& velocity_map() const { return M_; }
  double timestep() const { return m_->opt.timestep; }
  bool fixed_base() const { return fixed_base_; }

  Eigen::MatrixXd result(Quantity k) const override {
    if (k == Quantity::kMassMatrix) {
      Eigen::MatrixXd full(nv_, nv_);
      mj_fullM(m_, full.data(), d_->qM);  // symmetric, so row/column major does not matter
      return M_.transpose() * full * M_;
    }
    if (k == Quantity::kForwardDynamics) return Eigen::VectorXd(M_.fullPivLu().solve(out_) - w_);  // qacc = M_ (a + w)
    if (k == Quantity::kGravity) return M_.transpose() * out_;
    return Eigen::VectorXd(M_.transpose() * out_ + Dw_);  // generalized forces
  }

 private:
  int nv_;
  mjModel* m_ = nullptr;
  mjModel* m_nogravity_ = nullptr;
  mjData* d_ = nullptr;
  mjData* d_rest_ = nullptr;
  Eigen::MatrixXd M_;  // eom velocities -> MuJoCo qvel
  Eigen::VectorXd out_, w_, Dw_, f_;
  bool fixed_base_ = true;
  std::string inexact_;
};

class MujocoTransition : public TransitionPeer {
 public:
  MujocoTransition(const Model& model, const State& s)
      : peer_(model, s), nv_(model.nv), A_(Eigen::MatrixXd::Zero(2 * model.nv, 2 * model.nv)) {}
  void run() override { peer_.transition(A_); }
  // MuJoCo's A is row-major; qvel+ = qvel + h qacc, so its velocity rows are [h dqacc/dq, I + h dqacc/dv]
  Eigen::MatrixXd dqdd_dq() const override { return block(0, false); }
  Eigen::MatrixXd dqdd_dv() const override { return block(nv_, true); }

 private:
  Eigen::MatrixXd block(int column, bool identity) const {
    if (!peer_.fixed_base()) return {};
    const Eigen::MatrixXd At = A_.transpose();  // A_ holds the row-major matrix column-major
    Eigen::MatrixXd b = At.block(nv_, column, nv_, nv_);
    if (identity) b -= Eigen::MatrixXd::Identity(nv_, nv_);
    b /= peer_.timestep();
    const Eigen::MatrixXd& P = peer_.velocity_map();  // a permutation for fixed bases: qvel = P v
    return P.transpose() * b * P;
  }
  MujocoPeer peer_;
  int nv_;
  Eigen::MatrixXd A_;
};

}  // namespace

std::unique_ptr<Peer> make_mujoco_peer(const Model& model, const State& state) {
  return std::make_unique<MujocoPeer>(model, state);
}

std::unique_ptr<TransitionPeer> make_mujoco_transition_peer(const Model& model, const State& state) {
  return std::make_unique<MujocoTransition>(model, state);
}

}  // namespace eom::bench
