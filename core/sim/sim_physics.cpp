#include "imualign/core/sim_physics.h"

#include "imualign/core/units.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace imualign {

std::optional<Eigen::Matrix3d> mountRotation(const std::string &up)
{
    const std::string axes = "xyz";
    if (up.size() != 2 || (up[0] != '+' && up[0] != '-') || axes.find(up[1]) == std::string::npos)
        return std::nullopt;
    if (up == "-z")
        return Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
    const int k = int(axes.find(up[1]));
    Eigen::Vector3d fixture_axis = Eigen::Vector3d::Zero();
    fixture_axis[k] = up[0] == '+' ? 1.0 : -1.0;
    // The rotation taking fixture_axis onto table +z (the identity for +z).
    return Eigen::Matrix3d(Eigen::Quaterniond::FromTwoVectors(fixture_axis, Eigen::Vector3d::UnitZ()).toRotationMatrix());
}

Eigen::Vector3d fixtureFrameRateDps(double table_rate_dps, double table_position_deg,
                                    const Eigen::Matrix3d &table_R_fixture, double latitude_deg)
{
    Eigen::Vector3d w_table(0, 0, table_rate_dps);
    if (std::isfinite(latitude_deg)) {
        const double lat = units::degToRad(latitude_deg);
        const double omega = units::dphToDps(kEarthRateDph);
        const Eigen::Vector3d enu(0, omega * std::cos(lat), omega * std::sin(lat));
        w_table += Eigen::AngleAxisd(-units::degToRad(table_position_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix() * enu;
    }
    return table_R_fixture.transpose() * w_table;
}

Eigen::Vector3d twoAxisFixtureRateDps(const TableGeometry &g, double outer_rate_dps, double outer_deg,
                                      double inner_rate_dps, double inner_deg, double latitude_deg)
{
    Eigen::Vector3d w = g.fixtureRateDps(outer_rate_dps, outer_deg, inner_rate_dps, inner_deg);
    if (std::isfinite(latitude_deg)) {
        const double lat = units::degToRad(latitude_deg);
        const double omega = units::dphToDps(kEarthRateDph);
        const Eigen::Vector3d enu(0, omega * std::cos(lat), omega * std::sin(lat));
        w += g.baseRFixture(outer_deg, inner_deg).transpose() * enu;
    }
    return w;
}

double selfHeatingC(double t0_c, double rise_c, double tau_s, double t_s)
{
    return t0_c + rise_c * (1.0 - std::exp(-t_s / std::max(tau_s, 1e-9)));
}

ImuTruth simulatedUnitTruth(const SimUnitSpec &s)
{
    ImuTruth t = randomImuTruth(s.farm_seed * 1000 + std::uint64_t(s.unit), s.max_misalignment_deg, s.max_scale);
    t.noise = s.noise;
    std::mt19937_64 tc_rng(t.seed ^ 0x7E3Cull);
    std::uniform_real_distribution<double> tc(-s.max_temp_coeff_dps_per_c, s.max_temp_coeff_dps_per_c);
    for (int i = 0; i < 3; ++i)
        t.noise.temp_coeff_dps_per_c[i] = tc(tc_rng);
    t.reference_temperature_c = s.reference_temperature_c;
    t.sample_rate_hz = s.rate_hz;
    std::mt19937_64 th_rng(t.seed ^ 0x7E3D21ull);
    auto draw = [&th_rng](double bound) {
        return bound > 0 ? std::uniform_real_distribution<double>(-bound, bound)(th_rng) : 0.0;
    };
    for (int i = 0; i < 9; ++i) {
        t.M_per_c(i / 3, i % 3) = draw(s.max_M_per_c);
        t.M_per_c2(i / 3, i % 3) = draw(s.max_M_per_c2);
    }
    for (int i = 0; i < 3; ++i) {
        t.bias_per_c[i] = draw(s.max_bias_per_c_dps);
        t.bias_per_c2[i] = draw(s.max_bias_per_c2_dps);
    }
    return t;
}

}  // namespace imualign
