/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hydrodynamics/PassiveTracer.H"
#include <cmath>

namespace fiberCore
{

void PassiveTracer::layout
(
    const double* l,
    int N,
    double,
    SampleLayout& out
) const
{
    out.s.resize(2*N);
    out.weight.assign(2*N, 0.5);
    out.begin.resize(N + 1);
    for (int i = 0; i < N; ++i)
    {
        out.begin[i] = 2*i;
        out.s[2*i] = 0;
        out.s[2*i + 1] = l[i];
    }
    out.begin[N] = 2*N;
}


void PassiveTracer::resistance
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
    // F_q = c (u_q - v - w x r_q), r_q = s_q p, moments about the start
    R.Rvv.setZero();
    R.Rvw.setZero();
    R.Rwv.setZero();
    R.Rww.setZero();
    R.fF.setZero();
    R.fT.setZero();
    for (int q = 0; q < n; ++q)
    {
        const double c = 3*M_PI*flow[q].eta*d*weight[q];
        const Matrix3 S = skew(s[q]*p);
        R.Rvv += c*Matrix3::Identity();
        R.Rvw -= c*S;
        R.Rwv += c*S;
        R.Rww -= c*S*S;
        R.fF += c*flow[q].u;
        R.fT += c*S*flow[q].u;
    }
}


void PassiveTracer::rates
(
    const Vector3* p,
    const double* l,
    int N,
    const FlowSample* samples,
    Vector3* v,
    Vector3* w
)
{
    // Hinge velocities relative to the first hinge, V_{i+1} = V_i + du_perp
    // (the stretching part du.p p is what a rigid segment cannot follow);
    // sum of l_i (ubar_i - m_i) gives the first hinge's velocity
    Vector3 V = Vector3::Zero();
    Vector3 sum = Vector3::Zero();
    double L = 0;
    for (int i = 0; i < N; ++i)
    {
        const FlowSample& a = samples[2*i];
        const FlowSample& b = samples[2*i + 1];
        const Vector3 du = b.u - a.u;
        const Vector3 duPerp = du - du.dot(p[i])*p[i];
        const Vector3 Om = 0.5*(a.Omega + b.Omega);
        w[i] = p[i].cross(du)/l[i] + Om.dot(p[i])*p[i];
        v[i] = V;
        const Vector3 m = V + 0.5*duPerp;
        sum += l[i]*(0.5*(a.u + b.u) - m);
        L += l[i];
        V += duPerp;
    }
    const Vector3 v1 = sum/L;
    for (int i = 0; i < N; ++i)
    {
        v[i] += v1;
    }
}

} // End namespace fiberCore
