/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "integrate/BendingStability.H"
#include "flow/AnalyticFlows.H"
#include "integrate/TimeIntegrator.H"
#include <Eigen/Eigenvalues>
#include <cmath>

namespace fiberCore
{

double bendingMaxRate
(
    const HydrodynamicModel& hydro,
    int N,
    double l,
    double d,
    double E,
    double eta
)
{
    const int nh = N - 1;
    const double eps = 1e-7;
    const UniformFlow still(Vector3::Zero(), eta);
    StepperSettings set;
    set.scheme = TimeScheme::euler;
    set.bending.implicit = false;
    FiberStepper stepper(hydro, set, N);
    FiberMaterial m{d, E, 0};
    std::vector<Vector3> v(N), w(N);

    Eigen::MatrixXd G(nh, nh);
    for (int k = 0; k < nh; ++k)
    {
        // Planar chain in x-y, hinge k+1 bent by eps
        std::vector<Vector3> dirs(N);
        for (int i = 0; i < N; ++i)
        {
            const double phi = i > k ? eps : 0;
            dirs[i] = Vector3(std::cos(phi), std::sin(phi), 0);
        }
        FiberSet fs;
        fs.addFiber(Vector3::Zero(), dirs, std::vector<double>(N, l), m);
        stepper.solveRates(fs, 0, still, 0, nullptr, FiberStepper::Parts(),
            v.data(), w.data());
        for (int j = 0; j < nh; ++j)
        {
            // theta_{j+1} rate = (w_{j+1} - w_j).z in the plane
            G(j, k) = (w[j + 1].z() - w[j].z())/eps;
        }
    }
    const Eigen::VectorXcd ev = G.eigenvalues();
    double rate = 0;
    for (int j = 0; j < nh; ++j)
    {
        rate = std::max(rate, -ev[j].real());
    }
    return rate;
}


double bendingStableDt
(
    const HydrodynamicModel& hydro,
    int N,
    double l,
    double d,
    double E,
    double eta,
    TimeScheme scheme
)
{
    const double r = bendingMaxRate(hydro, N, l, d, E, eta);
    // Amplification root of y' = -lambda y reaches z = -1 at x = lambda dt:
    // Euler 1 - x = -1 (x = 2); AB2 z^2 - (1 - 3x/2) z - x/2 = 0 (x = 1);
    // bdf2 has none (A-stable: 1e30/lambda)
    return TimeIntegrator::builtIn(scheme).stabilityRadius()/r;
}

} // End namespace fiberCore
