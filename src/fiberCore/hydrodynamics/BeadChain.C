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

    // A bead on a hinge (to round-off) is shared: half of it is the end of
    // the earlier segment, half the start of the later one, so that the
    // layout of the reversed chain is the mirror image (a straight fiber
    // in compression then stays straight: issue 10)
    const double tie = 1e-9*ds;
    int k = 0;
    double S0 = 0;
    bool shared = false;
    for (int i = 0; i < N; ++i)
    {
        out.begin[i] = int(out.s.size());
        if (shared)
        {
            out.s.push_back(0.0);
            out.weight.push_back(0.5);
            shared = false;
        }
        // The last segment takes every remaining bead (round-off at S = L)
        const double S1 = (i == N - 1) ? 2*L : S0 + l[i];
        while (k < Nb)
        {
            const double Sk = (k + 0.5)*ds;
            if (i < N - 1 && std::abs(Sk - S1) <= tie)
            {
                out.s.push_back(l[i]);
                out.weight.push_back(0.5);
                shared = true;
                ++k;
                break;
            }
            if (!(Sk < S1))
            {
                break;
            }
            out.s.push_back(Sk - S0);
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
    const double* weight,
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
        // (weight 1 but for a bead shared by two segments at their hinge;
        // no weights given: every bead whole)
        const double wj = weight ? weight[j] : 1.0;
        const double xi = wj*6*M_PI*flow[j].eta*a;
        const double beta = wj*8*M_PI*flow[j].eta*a*a*a;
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
