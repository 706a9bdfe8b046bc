/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hydrodynamics/SlenderBody.H"
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fiberCore
{

namespace
{
    // Gauss-Legendre nodes/weights on [-1, 1], rows n = 1..4
    const double gx[4][4] =
    {
        {0, 0, 0, 0},
        {-0.5773502691896257, 0.5773502691896257, 0, 0},
        {-0.7745966692414834, 0, 0.7745966692414834, 0},
        {-0.8611363115940526, -0.3399810435848563,
          0.3399810435848563, 0.8611363115940526}
    };
    const double gw[4][4] =
    {
        {2, 0, 0, 0},
        {1, 1, 0, 0},
        {0.5555555555555556, 0.8888888888888889, 0.5555555555555556, 0},
        {0.3478548451374538, 0.6521451548625461,
         0.6521451548625461, 0.3478548451374538}
    };

    double clampedRp(double rp)
    {
        // Slender-body theory and Cox's fit need rp well above 1
        return std::max(rp, 2.0);
    }
}


SlenderBody::SlenderBody(int nGauss)
:
    nGauss_(nGauss)
{
    if (nGauss < 1 || nGauss > 4)
    {
        throw std::invalid_argument("SlenderBody: nGauss must be 1..4");
    }
}


double SlenderBody::coxRe(double rp)
{
    rp = clampedRp(rp);
    return 1.24*rp/std::sqrt(std::log(rp));
}


double SlenderBody::lambda(double rp)
{
    const double re = coxRe(rp);
    return (re*re - 1)/(re*re + 1);
}


void SlenderBody::layout
(
    const double* l,
    int N,
    double,
    SampleLayout& out
) const
{
    const int g = nGauss_ - 1;
    out.s.resize(N*nGauss_);
    out.weight.resize(N*nGauss_);
    out.begin.resize(N + 1);
    for (int i = 0; i < N; ++i)
    {
        out.begin[i] = i*nGauss_;
        for (int q = 0; q < nGauss_; ++q)
        {
            out.s[i*nGauss_ + q] = 0.5*l[i]*(1 + gx[g][q]);
            out.weight[i*nGauss_ + q] = 0.5*l[i]*gw[g][q];
        }
    }
    out.begin[N] = N*nGauss_;
}


void SlenderBody::resistance
(
    const Vector3& p,
    double,
    double L,
    double d,
    const double* s,
    const double* weight,
    int n,
    const FlowSample* flow,
    SegmentResistance& R
) const
{
    const double rp = clampedRp(L/d);
    const double ln2rp = std::log(2*rp);
    const double re = coxRe(rp);
    const double cPerp = 4*M_PI/(ln2rp + 0.5);
    const double cPar = 2*M_PI/(ln2rp - 0.5);
    const double cBeta = cPerp*L*L/(6*(re*re - 1));

    const Matrix3 pp = p*p.transpose();
    const Matrix3 perp = Matrix3::Identity() - pp;
    const Matrix3 Z1 = cPar*pp + cPerp*perp;

    double sumZ = 0;      // sum w eta
    double sumZS = 0;     // sum w eta s
    double sumZS2 = 0;    // sum w eta s^2
    double sumB = 0;
    Vector3 fF = Vector3::Zero();
    Vector3 fT = Vector3::Zero();
    for (int q = 0; q < n; ++q)
    {
        const double we = weight[q]*flow[q].eta;
        const Vector3 r = s[q]*p;
        const Vector3 f = we*(Z1*flow[q].u);
        sumZ += we;
        sumZS += we*s[q];
        sumZS2 += we*s[q]*s[q];
        sumB += we*cBeta;
        fF += f;
        fT += r.cross(f) + we*cBeta*flow[q].Omega;
    }
    // [r]_x Z = zetaPerp [r]_x because [r]_x p = 0
    const Matrix3 P = skew(p);
    R.Rvv = sumZ*Z1;
    R.Rvw = -cPerp*sumZS*P;
    R.Rwv = cPerp*sumZS*P;
    R.Rww = sumB*Matrix3::Identity() + cPerp*sumZS2*perp;
    R.fF = fF;
    R.fT = fT;
}

} // End namespace fiberCore
