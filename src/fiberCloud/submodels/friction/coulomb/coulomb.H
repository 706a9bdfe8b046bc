/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::frictionModels::coulomb

Description
    Regularised Coulomb friction (fiberCore PairContact):
    F_f = -mu F_ev dv_t/sqrt(|dv_t|^2 + epsV^2) at the contact point,
    explicit (rates of the last step). Chatter-free near sticking while
    mu F_ev < zeta epsV (docs/core-contact.md): the default epsV =
    0.1 shearRateRef lRef satisfies it for mu < 0.9 with F_ev ~ Aev.

Usage
    \verbatim
    friction
    {
        model       coulomb;
        coulombCoeffs
        {
            mu      0.3;        // Coulomb coefficient [-]
            // epsV 1e-5;       // regularisation velocity [m/s]
        }
    }
    \endverbatim

    \table
        Property | Description                       | Required | Default
        mu       | Coulomb friction coefficient [-]  | yes      |
        epsV     | regularisation velocity [m/s]     | no       | 0.1 shearRateRef lRef
    \endtable

SourceFiles
    coulomb.C

\*---------------------------------------------------------------------------*/

#ifndef frictionModels_coulomb_H
#define frictionModels_coulomb_H

#include "frictionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionModels
{

/*---------------------------------------------------------------------------*\
                          Class coulomb Declaration
\*---------------------------------------------------------------------------*/

class coulomb
:
    public frictionModel
{
    //- Coulomb coefficient, regularisation velocity (-1: default)
    const scalar mu_;
    const scalar epsV_;

    //- The regularisation velocity in use [m/s] (start)
    scalar epsVUsed_;


public:

    //- Runtime type information
    TypeName("coulomb");


    //- Construct from the "friction" dictionary
    explicit coulomb(const dictionary& dict);

    //- epsV default: 0.1 shearRateRef lRef
    void start(const scalar shearRateRef, const scalar lRef) override;

    //- f = mu fN dvt/sqrt(|dvt|^2 + epsV^2) (mu = 0: none)
    bool force
    (
        double fN,
        const fiberCore::Vector3& dvt,
        fiberCore::Vector3& f
    ) const override
    {
        return mu_ > 0
            && fiberCore::regularisedCoulomb(mu_, epsVUsed_, fN, dvt, f);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frictionModels
} // End namespace Foam

#endif

// ************************************************************************* //
