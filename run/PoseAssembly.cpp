// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/PoseAssembly.h>

#include <Eigen/Dense>

#include <cstdio>
#include <stdexcept>

namespace hydrosim {

using namespace SimTK;

std::vector<double> assemblePose(const UrdfMechanism& mechanism, const std::vector<double>& q,
                                 const std::vector<bool>& held, double tolerance) {
    if (held.size() != q.size()) throw std::invalid_argument("assemblePose: one held flag per coordinate");
    UrdfMechanism urdf = mechanism;
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    urdf.addTo(matter);
    system.realizeTopology();
    State s = system.getDefaultState();
    system.realizeModel(s);
    urdf.setCoordinates(s, q);

    // The free q's: those of the joints nothing holds (a joint with several coordinates moves as
    // a whole).
    std::vector<int> free;
    std::size_t c = 0;
    for (const UrdfJoint& j : urdf.joints()) {
        const std::size_t n = std::size_t(mapCoordinateCount(j.type));
        bool anyHeld = false;
        for (std::size_t k = 0; k < n; ++k) anyHeld = anyHeld || held[c + k];
        c += n;
        if (anyHeld || j.locked || n == 0) continue;
        const int q0 = urdf.firstQIndex(s, j.name), nq = urdf.numQ(s, j.name);
        for (int k = 0; k < nq; ++k) free.push_back(q0 + k);
    }
    // Gauss-Newton on the position errors over the free q's, least-norm steps through
    // Pq = d(perr)/dq: Simbody's Assembler (an optimizer) refuses the redundant equations that a
    // ball closing a planar linkage has. Matter's QErr holds perr first, then the quaternions'.
    const SubsystemIndex sub = matter.getMySubsystemIndex();
    for (int iteration = 0; iteration < 50; ++iteration) {
        system.realize(s, Stage::Position);
        const Vector& qErr = s.getQErr(sub);
        if (qErr.size() == 0 || qErr.normInf() <= tolerance / 100) break;
        Matrix Pq;
        matter.calcPq(s, Pq);
        const int mp = Pq.nrow();
        ::Eigen::MatrixXd A(mp, int(free.size()));
        ::Eigen::VectorXd e(mp);
        for (int r = 0; r < mp; ++r) {
            e(r) = qErr[r];
            for (std::size_t k = 0; k < free.size(); ++k) A(r, ::Eigen::Index(k)) = Pq(r, free[k]);
        }
        const ::Eigen::VectorXd dq = A.completeOrthogonalDecomposition().solve(-e);
        for (std::size_t k = 0; k < free.size(); ++k) s.updQ()[free[k]] += dq(::Eigen::Index(k));
        matter.normalizeQuaternions(s);
    }
    system.realize(s, Stage::Position);
    const double error = s.getQErr().size() ? s.getQErr().normInf() : 0;
    if (!(error <= tolerance)) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "the constraints cannot be met with the coordinates the scenario gives: the closest pose of "
                      "the others leaves a constraint error of %.3g (m or rad)",
                      error);
        throw std::runtime_error(buf);
    }
    std::vector<double> out(q.size());
    urdf.getCoordinates(s, out.data());
    return out;
}

} // namespace hydrosim
