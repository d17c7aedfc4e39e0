#include "imualign/core/alignment.h"

#include "imualign/core/errors.h"
#include "imualign/core/units.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace imualign {
namespace {

double conditionNumber(const Eigen::Matrix3d &M)
{
    // GCC 12 reports a false "maybe uninitialized" inside Eigen's fixed-size SVD.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(M);
    const Eigen::Vector3d s = svd.singularValues();
#pragma GCC diagnostic pop
    return s[2] > 0 ? s[0] / s[2] : std::numeric_limits<double>::infinity();
}

struct Decomposed {
    Eigen::Vector3d scale;
    Eigen::Matrix3d phi_deg;
    Eigen::Vector3d psi_deg;
};

Decomposed decompose(const Eigen::Matrix3d &M)
{
    Decomposed d;
    for (int i = 0; i < 3; ++i) {
        const double s = M.row(i).norm();
        d.scale[i] = s;
        for (int j = 0; j < 3; ++j)
            d.phi_deg(i, j) = i == j ? 0.0 : units::radToDeg(std::asin(std::clamp(M(i, j) / s, -1.0, 1.0)));
        d.psi_deg[i] = units::radToDeg(std::acos(std::clamp(M(i, i) / s, -1.0, 1.0)));
    }
    return d;
}

}  // namespace

AlignmentMatrix alignmentFromResponse(const Eigen::Matrix3d &M, const Eigen::Matrix3d &M_u, double max_condition)
{
    if (!M.allFinite())
        throw IllConditionedError("response matrix M has non-finite elements: cannot form M^-1",
                                  std::numeric_limits<double>::infinity());
    const double cond = conditionNumber(M);
    if (!(cond <= max_condition))
        throw IllConditionedError("response matrix M is " + std::string(std::isinf(cond) ? "singular" : "ill-conditioned") +
                                      " (condition number " + formatNumber(cond) + ", limit " +
                                      formatNumber(max_condition) + "): refusing to form M^-1",
                                  cond);
    AlignmentMatrix a;
    a.condition = cond;
    a.A = M.inverse();
    // dA = -A dM A  ->  dA_ij = -sum_kl A_ik dM_kl A_lj, independent dM_kl.
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double var = 0;
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) {
                    const double g = a.A(i, k) * a.A(l, j);
                    var += g * g * M_u(k, l) * M_u(k, l);
                }
            a.A_u(i, j) = std::sqrt(var);
        }
    return a;
}

Eigen::Vector3d applyAlignment(const Eigen::Matrix3d &A, const Eigen::Vector3d &g_dps, const Eigen::Vector3d &bias_dps)
{
    return A * (g_dps - bias_dps);
}

void applyAlignmentInPlace(const Eigen::Matrix3d &A, Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, 3>> samples_dps,
                    const Eigen::Vector3d &bias_dps)
{
    samples_dps.rowwise() -= bias_dps.transpose();
    samples_dps = samples_dps * A.transpose();
}

MisalignmentDecomposition decomposeResponse(const Eigen::Matrix3d &M, const Eigen::Matrix3d &M_u)
{
    for (int i = 0; i < 3; ++i)
        require(M.row(i).norm() > 0 && M.row(i).allFinite(), "row " + std::to_string(i + 1) + " of M (norm)",
                M.row(i).norm(), "must be finite and nonzero (a dead gyro cannot be decomposed)");
    const Decomposed d = decompose(M);
    MisalignmentDecomposition out;
    out.scale_factor = d.scale;
    out.scale_error_ppm = (d.scale.array() - 1.0) * 1e6;
    out.phi_deg = d.phi_deg;
    out.psi_deg = d.psi_deg;

    // First-order propagation by central differences: the angles are smooth in
    // M, and a numerical Jacobian avoids hand-derived formulas for each output.
    Eigen::Vector3d var_scale = Eigen::Vector3d::Zero();
    Eigen::Matrix3d var_phi = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
            if (M_u(k, l) == 0.0)
                continue;
            const double h = 1e-6 * std::max(1.0, std::abs(M(k, l)));
            Eigen::Matrix3d mp = M, mm = M;
            mp(k, l) += h;
            mm(k, l) -= h;
            const Decomposed p = decompose(mp), m = decompose(mm);
            const Eigen::Vector3d ds = (p.scale - m.scale) / (2 * h) * M_u(k, l);
            const Eigen::Matrix3d dphi = (p.phi_deg - m.phi_deg) / (2 * h) * M_u(k, l);
            var_scale += ds.array().square().matrix();
            var_phi += dphi.array().square().matrix();
        }
    out.scale_error_u_ppm = var_scale.array().sqrt() * 1e6;
    out.phi_u_deg = var_phi.array().sqrt();
    return out;
}

std::vector<VerificationResidual> verifyAlignment(const Eigen::Matrix3d &A, std::span<const VerificationPair> pairs)
{
    std::vector<VerificationResidual> out;
    out.reserve(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const auto &p = pairs[k];
        const std::string where = "verification pair " + std::to_string(k);
        require(p.axis.allFinite() && p.axis.norm() > 0, where + " axis norm", p.axis.norm(), "must be nonzero");
        require(std::isfinite(p.rate_dps) && p.rate_dps > 0, where + " rate (deg/s)", p.rate_dps, "must be > 0");
        VerificationResidual r;
        r.axis = p.axis.normalized();
        const double two_w = 2.0 * p.rate_dps;
        r.corrected_direction = A * (p.gyro_pos_dps - p.gyro_neg_dps) / two_w;
        const Eigen::Vector3d var_g = p.gyro_pos_u_dps.array().square() + p.gyro_neg_u_dps.array().square();
        const Eigen::Matrix3d cov = A * var_g.asDiagonal() * A.transpose() / (two_w * two_w);

        const double along = r.corrected_direction.dot(r.axis);
        const Eigen::Vector3d perp = r.corrected_direction - along * r.axis;
        r.misalignment_deg = units::radToDeg(std::atan2(perp.norm(), along));
        r.scale_error_ppm = (along - 1.0) * 1e6;
        // Perpendicular noise: RMS magnitude of the projected covariance, i.e.
        // the misalignment a perfect matrix would show from noise alone.
        const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - r.axis * r.axis.transpose();
        r.misalignment_u_deg = units::radToDeg(std::sqrt((P * cov * P).trace()) / std::abs(along));
        r.scale_error_u_ppm = std::sqrt(r.axis.dot(cov * r.axis)) * 1e6;
        out.push_back(r);
    }
    return out;
}

}  // namespace imualign
