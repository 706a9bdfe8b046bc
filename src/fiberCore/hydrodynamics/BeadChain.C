/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hydrodynamics/BeadChain.H"
#include <algorithm>
#include <cmath>

namespace fiberCore
{

int BeadChain::nBeads(double L, double d)
{
    return std::max(1, int(std::lround(L/d)));
}


void BeadChain::layout
(
    const double* l,
    int N,
    double d,
    SampleLayout& out
) const
{
    double L = 0;
    for (int i = 0; i < N; ++i)
    {
        L += l[i];
    }
    const int Nb = nBeads(L, d);
    const double ds = L/Nb;

    out.s.clear();
    out.weight.clear();
    out.begin.resize(N + 1);

    int k = 0;
    double S0 = 0;
    for (int i = 0; i < N; ++i)
    {
        out.begin[i] = int(out.s.size());
        // The last segment takes every remaining bead (round-off at S = L)
        const double S1 = (i == N - 1) ? 2*L : S0 + l[i];
        while (k < Nb && (k + 0.5)*ds < S1)
        {
            out.s.push_back((k + 0.5)*ds - S0);
            out.weight.push_back(1.0);
            ++k;
        }
        if (int(out.s.size()) == out.begin[i])
        {
            out.s.push_back(0.5*l[i]);
            out.weight.push_back(1.0);
        }
        S0 += l[i];
    }
    out.begin[N] = int(out.s.size());
}


void BeadChain::resistance
(
    const Vector3& p,
    double,
    double,
    double d,
    const double* s,
    const double*,
    int n,
    const FlowSample* flow,
    SegmentResistance& R
) const
{
    const double a = 0.5*d;
    double sumXi = 0;
    double sumXiS = 0;
    double sumXiS2 = 0;
    double sumBeta = 0;
    R.fF.setZero();
    R.fT.setZero();
    for (int j = 0; j < n; ++j)
    {
        const double xi = 6*M_PI*flow[j].eta*a;
        const double beta = 8*M_PI*flow[j].eta*a*a*a;
        const Vector3 r = s[j]*p;
        sumXi += xi;
        sumXiS += xi*s[j];
        sumXiS2 += xi*s[j]*s[j];
        sumBeta += beta;
        R.fF += xi*flow[j].u;
        R.fT += beta*flow[j].Omega + xi*r.cross(flow[j].u);
    }
    // r_j = s_j p: sum xi [r]_x = (sum xi s) [p]_x and
    // -sum xi [r]_x[r]_x = (sum xi s^2)(I - p p^T)
    const Matrix3 P = skew(p);
    const Matrix3 perp = Matrix3::Identity() - p*p.transpose();
    R.Rvv = sumXi*Matrix3::Identity();
    R.Rvw = -sumXiS*P;
    R.Rwv = sumXiS*P;
    R.Rww = sumBeta*Matrix3::Identity() + sumXiS2*perp;
}

} // End namespace fiberCore
