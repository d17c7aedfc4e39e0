#pragma once
// The alignment matrix A = M^-1 (article eq. 15), its application to gyro
// samples, the decomposition of M into scale factors and misalignment angles
// for reports, and the residuals of corrected data in a verification run.
//
// Frames: M maps a rate in the reference (table) frame to the gyro outputs in
// the unit frame, G = M w + b. A maps unit-frame outputs back: w = A (G - b).

#include <Eigen/Core>

#include <span>
#include <vector>

namespace imualign {

struct AlignmentMatrix {
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();    // M^-1
    Eigen::Matrix3d A_u = Eigen::Matrix3d::Zero();      // first-order standard uncertainty
    double condition = 1;                               // 2-norm condition number of M
};

// Default limit on cond(M). A gyro triad within a few degrees of its axes has
// cond(M) close to 1; anything beyond this is a wiring or sign fault, a dead
// axis or a wrong fixture orientation, not a misalignment to correct.
inline constexpr double kDefaultMaxCondition = 10.0;

// A = M^-1 with uncertainty propagated from independent element
// uncertainties M_u (dA = -A dM A). Throws IllConditionedError naming the
// condition number when M is singular or cond(M) > max_condition.
AlignmentMatrix alignmentFromResponse(const Eigen::Matrix3d &M,
                                      const Eigen::Matrix3d &M_u = Eigen::Matrix3d::Zero(),
                                      double max_condition = kDefaultMaxCondition);

// Corrected rate of one sample: A (g - bias).
Eigen::Vector3d applyAlignment(const Eigen::Matrix3d &A, const Eigen::Vector3d &g_dps,
                               const Eigen::Vector3d &bias_dps = Eigen::Vector3d::Zero());

// In place over a batch, one sample per row (x, y, z columns).
void applyAlignmentInPlace(const Eigen::Matrix3d &A, Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, 3>> samples_dps,
                    const Eigen::Vector3d &bias_dps = Eigen::Vector3d::Zero());

// M = diag(s) * U with unit rows U: gyro i senses along the unit vector u_i
// with scale factor s_i. Angles in degrees: phi_ij = asin(u_ij) is gyro i's
// tilt toward reference axis j (the article's phi_ij), psi_i = acos(u_ii) its
// total misalignment (Psi_i); scale errors s_i - 1 in ppm. Uncertainties are
// first-order propagations of independent element uncertainties.
struct MisalignmentDecomposition {
    Eigen::Vector3d scale_factor = Eigen::Vector3d::Ones();
    Eigen::Vector3d scale_error_ppm = Eigen::Vector3d::Zero();
    Eigen::Vector3d scale_error_u_ppm = Eigen::Vector3d::Zero();
    Eigen::Matrix3d phi_deg = Eigen::Matrix3d::Zero();    // off-diagonal used; diagonal zero
    Eigen::Matrix3d phi_u_deg = Eigen::Matrix3d::Zero();
    Eigen::Vector3d psi_deg = Eigen::Vector3d::Zero();    // total misalignment per gyro
};

// Precondition: every row of M nonzero.
MisalignmentDecomposition decomposeResponse(const Eigen::Matrix3d &M,
                                            const Eigen::Matrix3d &M_u = Eigen::Matrix3d::Zero());

// A verification pair: the table turns about the unit vector axis (reference
// frame; any direction, e.g. a skewed axis) at +w and -w.
struct VerificationPair {
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    double rate_dps = 0;                                     // w > 0
    Eigen::Vector3d gyro_pos_dps = Eigen::Vector3d::Zero();  // mean output at +w
    Eigen::Vector3d gyro_neg_dps = Eigen::Vector3d::Zero();  // mean output at -w
    Eigen::Vector3d gyro_pos_u_dps = Eigen::Vector3d::Zero();
    Eigen::Vector3d gyro_neg_u_dps = Eigen::Vector3d::Zero();
};

// What the corrected data says about one verification axis:
// d = A (G+ - G-) / (2w) should equal the axis; its angle to the axis is the
// residual misalignment and d.axis - 1 the residual scale error.
struct VerificationResidual {
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    Eigen::Vector3d corrected_direction = Eigen::Vector3d::UnitX();  // d
    double misalignment_deg = 0;
    double misalignment_u_deg = 0;
    double scale_error_ppm = 0;
    double scale_error_u_ppm = 0;
};

// Uses only differences, so the bias cancels. A is applied without its own
// uncertainty: the verification judges the matrix that will be shipped.
// Preconditions: axis nonzero (normalised here), rate_dps > 0.
std::vector<VerificationResidual> verifyAlignment(const Eigen::Matrix3d &A,
                                                  std::span<const VerificationPair> pairs);

}  // namespace imualign
