// bench/rnea_compare.cpp — the arm's inverse dynamics in ArmFatigue, MuJoCo and
// Pinocchio, side by side in one process, checked against each other and then
// called N times each so that callgrind can count the instructions per call.
//
// The arm is the paper's, built here from its equations and nothing else:
// the 70 kg / 1.70 m worker's segments (Eq. 7-8: m_u = 0.549 * 0.051 M,
// m_f = 0.451 * 0.051 M, h_u = 0.186 H, h_f = 0.146 H, radii h/8, centres of
// mass at mid-segment; Eq. 9: solid cylinders), the modified-DH chain of
// Table 3 (alpha = -pi/2 x4, +pi/2; d = 0; r = (0, 0, -h_u, 0, 0);
// theta_ini = (-pi/2, -pi/2, -pi/2, 0, 0)), a 3.5 kg tool as a point mass
// 0.02 m beyond the hand on the forearm axis, and the 24.525 N thrust along
// the forearm axis at the hand, pushing toward the elbow.
//
// - ArmFatigue: af_arm_joint_torques of the C API (libarmfatigue.so);
// - MuJoCo: a model compiled from an MJCF string written below (the joint axes
//   and points of the chain at q = 0, two bodies: the upper arm carries joints
//   1-3, the forearm joints 4-5 and the tool merged into its inertia); per
//   call mj_kinematics, mj_comPos, mj_comVel, mj_rne, and mj_applyFT for the
//   thrust (tau = M qdd + c(q, qd) - J^T f);
// - Pinocchio: a Model of five revolute-z joints placed by the DH table, the
//   upper arm on joint 3, forearm and tool on joint 5, the thrust as an
//   external force on joint 5; per call pinocchio::rnea with fext.
//
//   usage: rnea_compare static|moving N
//
// The postures are bench/drive.c's moving table (q1 in [-60, 0] deg, q4 in
// [-120, -30] deg, 64 pairs, q2 = q3 = q5 = 0). "static" has qd = qdd = 0
// (the FMU's case); "moving" adds joint velocities and accelerations. Before
// timing, every posture is computed by all three and compared: the largest
// difference, relative to max(1, |tau|), must be below 1e-9 (exit status 1
// otherwise).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <mujoco/mujoco.h>

#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/rnea.hpp>

extern "C" {
#include "arm_fatigue.h"
}

namespace {

const double PI = std::acos(-1.0);
const double DEG = PI / 180.0;
const double G = 9.81, BODY_MASS = 70.0, BODY_HEIGHT = 1.70;
const double TOOL_MASS = 3.5, TOOL_OFFSET = 0.02, THRUST = 24.525;

// Eq. 7-9.
const double M_U = 0.549 * 0.051 * BODY_MASS, M_F = 0.451 * 0.051 * BODY_MASS;
const double H_U = 0.186 * BODY_HEIGHT, H_F = 0.146 * BODY_HEIGHT;
const double R_U = H_U / 8.0, R_F = H_F / 8.0;
double transverse(double m, double r, double h) { return m * (3.0 * r * r + h * h) / 12.0; }
double axial(double m, double r) { return m * r * r / 2.0; }

// Table 3.
const double ALPHA[5] = {-PI / 2, -PI / 2, -PI / 2, -PI / 2, PI / 2};
const double R_DH[5] = {0.0, 0.0, -H_U, 0.0, 0.0};
const double THETA_INI[5] = {-PI / 2, -PI / 2, -PI / 2, 0.0, 0.0};

// ---- a little 3-D algebra for the chain at q = 0 ----
struct Mat3 {
    double a[3][3];
};
Mat3 mul(const Mat3 &x, const Mat3 &y) {
    Mat3 r{};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++) r.a[i][j] += x.a[i][k] * y.a[k][j];
    return r;
}
Mat3 rot_x(double t) { return Mat3{{{1, 0, 0}, {0, std::cos(t), -std::sin(t)}, {0, std::sin(t), std::cos(t)}}}; }
Mat3 rot_z(double t) { return Mat3{{{std::cos(t), -std::sin(t), 0}, {std::sin(t), std::cos(t), 0}, {0, 0, 1}}}; }

// The constant part of the link transform: Rx(alpha) Tx(d) Rz(theta_ini) Tz(r) with d = 0.
void link_offset(int j, Mat3 &rot, double pos[3]) {
    rot = mul(rot_x(ALPHA[j]), rot_z(THETA_INI[j]));
    for (int i = 0; i < 3; i++) pos[i] = rot.a[i][2] * R_DH[j];
}

// ---- the test cases ----
struct Case {
    double q[5], qd[5], qdd[5];
};
Case cases[64];

void make_cases(bool moving) {
    for (int k = 0; k < 64; k++) {
        Case &c = cases[k];
        // bench/drive.c's table.
        double q1 = (-60.0 + 60.0 * k / 63) * DEG, q4 = (-120.0 + 90.0 * ((23 * k) % 64) / 63) * DEG;
        double q[5] = {q1, 0.0, 0.0, q4, 0.0};
        for (int j = 0; j < 5; j++) {
            c.q[j] = q[j];
            c.qd[j] = moving ? 0.5 * std::sin(0.7 * k + j) : 0.0;
            c.qdd[j] = moving ? 3.0 * std::cos(0.3 * k - 2.0 * j) : 0.0;
        }
    }
}

// ---- ArmFatigue ----
AfArm *af_arm = nullptr;
AfLoads af_loads;
const AfTorsoMotion af_still = {};  // the paper's torso, as the other two libraries have it

void armfatigue_setup() {
    AfArmParameters p;
    if (af_arm_parameters_default(&p) != AF_OK || af_arm_new(&p, &af_arm) != AF_OK) {
        std::fprintf(stderr, "af_arm_new: %s\n", af_last_error_message());
        std::exit(2);
    }
    af_loads.tool_mass = TOOL_MASS;
    af_loads.thrust = THRUST;
    af_loads.hand_force[0] = af_loads.hand_force[1] = af_loads.hand_force[2] = 0.0;
}

__attribute__((noinline)) void armfatigue_rnea(const Case &c, double tau[5]) {
    if (af_arm_joint_torques(af_arm, c.q, c.qd, c.qdd, &af_loads, &af_still, tau) != AF_OK) std::abort();
}

// ---- MuJoCo ----
mjModel *mj_model = nullptr;
mjData *mj_data = nullptr;
int mj_forearm = -1;

std::string mjcf() {
    // Joint axes and points at q = 0 (base frame): the chain hangs straight down.
    Mat3 r{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    double o[3] = {0, 0, 0}, axis[5][3], origin[5][3];
    for (int j = 0; j < 5; j++) {
        Mat3 lr;
        double lp[3];
        link_offset(j, lr, lp);
        for (int i = 0; i < 3; i++) o[i] += r.a[i][0] * lp[0] + r.a[i][1] * lp[1] + r.a[i][2] * lp[2];
        r = mul(r, lr);
        for (int i = 0; i < 3; i++) axis[j][i] = r.a[i][2], origin[j][i] = o[i];
    }
    // Joints 1-3 turn about lines through the shoulder (origin 3 is the elbow,
    // on the upper arm's axis, which passes through the shoulder).
    const double *elbow = origin[2];
    // Forearm and tool as one body about the elbow, along -z at q = 0.
    double m = M_F + TOOL_MASS, c_f = H_F / 2.0, c_t = H_F + TOOL_OFFSET;
    double com = (M_F * c_f + TOOL_MASS * c_t) / m;
    double i_t = transverse(M_F, R_F, H_F) + M_F * (c_f - com) * (c_f - com) + TOOL_MASS * (c_t - com) * (c_t - com);
    char buf[4096];
    std::string s = "<mujoco model=\"armfatigue-arm\">\n  <option gravity=\"0 0 -9.81\"/>\n  <worldbody>\n";
    s += "    <body name=\"upper_arm\" pos=\"0 0 0\">\n";
    for (int j = 0; j < 3; j++) {
        std::snprintf(buf, sizeof buf, "      <joint name=\"q%d\" type=\"hinge\" pos=\"0 0 0\" axis=\"%.17g %.17g %.17g\"/>\n",
                      j + 1, axis[j][0], axis[j][1], axis[j][2]);
        s += buf;
    }
    std::snprintf(buf, sizeof buf, "      <inertial pos=\"0 0 %.17g\" mass=\"%.17g\" diaginertia=\"%.17g %.17g %.17g\"/>\n",
                  -H_U / 2.0, M_U, transverse(M_U, R_U, H_U), transverse(M_U, R_U, H_U), axial(M_U, R_U));
    s += buf;
    std::snprintf(buf, sizeof buf, "      <body name=\"forearm\" pos=\"%.17g %.17g %.17g\">\n", elbow[0], elbow[1],
                  elbow[2]);
    s += buf;
    for (int j = 3; j < 5; j++) {
        std::snprintf(buf, sizeof buf,
                      "        <joint name=\"q%d\" type=\"hinge\" pos=\"0 0 0\" axis=\"%.17g %.17g %.17g\"/>\n", j + 1,
                      axis[j][0], axis[j][1], axis[j][2]);
        s += buf;
    }
    std::snprintf(buf, sizeof buf,
                  "        <inertial pos=\"0 0 %.17g\" mass=\"%.17g\" diaginertia=\"%.17g %.17g %.17g\"/>\n", -com, m,
                  i_t, i_t, axial(M_F, R_F));
    s += buf;
    s += "      </body>\n    </body>\n  </worldbody>\n</mujoco>\n";
    return s;
}

void mujoco_setup(bool print) {
    std::string xml = mjcf();
    if (print) std::fputs(xml.c_str(), stdout);
    char error[1000] = "";
    mjSpec *spec = mj_parseXMLString(xml.c_str(), nullptr, error, sizeof error);
    if (!spec) {
        std::fprintf(stderr, "mj_parseXMLString: %s\n", error);
        std::exit(2);
    }
    mj_model = mj_compile(spec, nullptr);
    mj_deleteSpec(spec);
    if (!mj_model) {
        std::fprintf(stderr, "mj_compile failed\n");
        std::exit(2);
    }
    mj_data = mj_makeData(mj_model);
    mj_forearm = mj_name2id(mj_model, mjOBJ_BODY, "forearm");
}

__attribute__((noinline)) void mujoco_rnea(const Case &c, double tau[5]) {
    mjData *d = mj_data;
    for (int j = 0; j < 5; j++) d->qpos[j] = c.q[j], d->qvel[j] = c.qd[j], d->qacc[j] = c.qdd[j];
    mj_kinematics(mj_model, d);
    mj_comPos(mj_model, d);
    mj_comVel(mj_model, d);
    mj_rne(mj_model, d, 1, tau);
    // The thrust at the hand (0, 0, -h_f) of the forearm body, along its +z
    // (toward the elbow); tau -= J^T f.
    const double *x = d->xmat + 9 * mj_forearm, *p = d->xpos + 3 * mj_forearm;
    double f[3] = {-THRUST * x[2], -THRUST * x[5], -THRUST * x[8]};
    double hand[3] = {p[0] - H_F * x[2], p[1] - H_F * x[5], p[2] - H_F * x[8]};
    mj_applyFT(mj_model, d, f, nullptr, hand, mj_forearm, tau);
}

// ---- Pinocchio ----
pinocchio::Model pin_model;
pinocchio::Data *pin_data = nullptr;
std::vector<pinocchio::Force> pin_fext;
Eigen::VectorXd pin_q(5), pin_v(5), pin_a(5);

void pinocchio_setup() {
    using namespace pinocchio;
    pin_model.gravity.linear(Eigen::Vector3d(0.0, 0.0, -G));
    JointIndex parent = 0;
    for (int j = 0; j < 5; j++) {
        Mat3 lr;
        double lp[3];
        link_offset(j, lr, lp);
        Eigen::Matrix3d rot;
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) rot(a, b) = lr.a[a][b];
        parent = pin_model.addJoint(parent, JointModelRZ(), SE3(rot, Eigen::Vector3d(lp[0], lp[1], lp[2])),
                                    "q" + std::to_string(j + 1));
    }
    auto cylinder = [](double m, double r, double h) {
        return Eigen::Vector3d(transverse(m, r, h), transverse(m, r, h), axial(m, r)).asDiagonal().toDenseMatrix();
    };
    // Upper arm on link 3: from the shoulder o3 + h_u z3 to the elbow o3.
    pin_model.appendBodyToJoint(3, Inertia(M_U, Eigen::Vector3d(0, 0, H_U / 2.0), cylinder(M_U, R_U, H_U)),
                                SE3::Identity());
    // Forearm and tool on link 5, along -z5 from the elbow.
    pin_model.appendBodyToJoint(5, Inertia(M_F, Eigen::Vector3d(0, 0, -H_F / 2.0), cylinder(M_F, R_F, H_F)),
                                SE3::Identity());
    pin_model.appendBodyToJoint(
        5, Inertia(TOOL_MASS, Eigen::Vector3d(0, 0, -(H_F + TOOL_OFFSET)), Eigen::Matrix3d::Zero()), SE3::Identity());
    pin_data = new Data(pin_model);
    // The thrust (0, 0, thrust) in frame 5 at the hand (0, 0, -h_f): its
    // moment about o5 is (0, 0, -h_f) x (0, 0, thrust) = 0.
    pin_fext.assign(pin_model.njoints, Force::Zero());
    pin_fext[5] = Force(Eigen::Vector3d(0, 0, THRUST), Eigen::Vector3d::Zero());
}

__attribute__((noinline)) void pinocchio_rnea(const Case &c, double tau[5]) {
    for (int j = 0; j < 5; j++) pin_q[j] = c.q[j], pin_v[j] = c.qd[j], pin_a[j] = c.qdd[j];
    const Eigen::VectorXd &t = pinocchio::rnea(pin_model, *pin_data, pin_q, pin_v, pin_a, pin_fext);
    for (int j = 0; j < 5; j++) tau[j] = t[j];
}

double difference(const double a[5], const double b[5]) {
    double scale = 1.0, e = 0.0;
    for (int j = 0; j < 5; j++) scale = std::fmax(scale, std::fabs(b[j]));
    for (int j = 0; j < 5; j++) e = std::fmax(e, std::fabs(a[j] - b[j]));
    return e / scale;
}

}  // namespace

int main(int argc, char **argv) {
    if (argc < 3 || (std::strcmp(argv[1], "static") != 0 && std::strcmp(argv[1], "moving") != 0 &&
                     std::strcmp(argv[1], "mjcf") != 0)) {
        std::fprintf(stderr, "usage: %s static|moving|mjcf N\n", argv[0]);
        return 2;
    }
    long n = std::strtol(argv[2], nullptr, 10);
    make_cases(std::strcmp(argv[1], "moving") == 0);
    armfatigue_setup();
    mujoco_setup(std::strcmp(argv[1], "mjcf") == 0);
    pinocchio_setup();
    if (std::strcmp(argv[1], "mjcf") == 0) return 0;

    double worst_mj = 0.0, worst_pin = 0.0, sample[3][5];
    for (int k = 0; k < 64; k++) {
        double af[5], mj[5], pin[5];
        armfatigue_rnea(cases[k], af);
        mujoco_rnea(cases[k], mj);
        pinocchio_rnea(cases[k], pin);
        worst_mj = std::fmax(worst_mj, difference(mj, af));
        worst_pin = std::fmax(worst_pin, difference(pin, af));
        if (k == 21)
            for (int j = 0; j < 5; j++) sample[0][j] = af[j], sample[1][j] = mj[j], sample[2][j] = pin[j];
    }
    std::printf("MuJoCo %s, Pinocchio %d.%d.%d, %s case, 64 postures\n", mj_versionString(), PINOCCHIO_MAJOR_VERSION,
                PINOCCHIO_MINOR_VERSION, PINOCCHIO_PATCH_VERSION, argv[1]);
    const char *names[3] = {"ArmFatigue", "MuJoCo", "Pinocchio"};
    for (int i = 0; i < 3; i++)
        std::printf("  posture 21 %-10s tau = %+.15f %+.15f %+.15f %+.15f %+.15f\n", names[i], sample[i][0],
                    sample[i][1], sample[i][2], sample[i][3], sample[i][4]);
    std::printf("largest difference from ArmFatigue, relative to max(1, |tau|): MuJoCo %.3g, Pinocchio %.3g\n",
                worst_mj, worst_pin);
    if (!(worst_mj < 1e-9 && worst_pin < 1e-9)) {
        std::fprintf(stderr, "the three disagree by more than 1e-9\n");
        return 1;
    }

    double sink = 0.0, tau[5];
    for (long i = 0; i < n; i++) {
        armfatigue_rnea(cases[i & 63], tau);
        sink += tau[0];
    }
    for (long i = 0; i < n; i++) {
        mujoco_rnea(cases[i & 63], tau);
        sink += tau[0];
    }
    for (long i = 0; i < n; i++) {
        pinocchio_rnea(cases[i & 63], tau);
        sink += tau[0];
    }
    std::printf("%ld calls each (checksum %.6f)\n", n, sink);
    mj_deleteData(mj_data);
    mj_deleteModel(mj_model);
    delete pin_data;
    af_arm_free(af_arm);
    return 0;
}
