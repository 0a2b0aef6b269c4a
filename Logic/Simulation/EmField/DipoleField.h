#pragma once

#include <Eigen/Core>

namespace emtrust {

// The quasi-static field of a magnetic point dipole, in the simulator's normalised units: every
// field is expressed as μ0/(4π) times a moment over a length cubed, with the transmitter coils
// carrying unit moments. The tracker's pose solution is invariant to a common scale of all fields
// (a ratio of fields fixes the distance), so the SI constants never enter.
//
// For a dipole with moment m and the field point at offset r from it,
//   B(r) = (3 (m·r̂) r̂ − m) / |r|³ = K(r) m,   K(r) = (3 r̂ r̂ᵀ − I) / |r|³.
// The field is linear in the moment, so a set of dipoles at one point (three coils, an image or
// an induced moment per coil) is one product K(r) M with the moments as the columns of M.

// K(r) above, for an offset (field point minus dipole position) in millimetres. Symmetric.
Eigen::Matrix3d DipoleKernel(const Eigen::Vector3d& offset_mm);

// Jacobian ∂B/∂r of the dipole field B(r) = K(r) m with respect to the offset. Differentiating
// B_a = 3 (m·r) r_a / |r|⁵ − m_a / |r|³ term by term gives
//   ∂B_a/∂r_b = 3/|r|⁵ · (r_a m_b + m_a r_b + (m·r) δ_ab − 5 (m·r) r_a r_b / |r|²),
// which is symmetric because a source-free static field is the gradient of a potential.
Eigen::Matrix3d DipoleFieldJacobian(const Eigen::Vector3d& moment,
                                    const Eigen::Vector3d& offset_mm);

}  // namespace emtrust
