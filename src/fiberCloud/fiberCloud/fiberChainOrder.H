/*---------------------------------------------------------------------------*\
  fiberFoam: fiber-segment simulation in OpenFOAM flows
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Segments into chains: the one grouping of segments by (fiberId,
    segmentIndex) that the cloud's gather and fiberPostProcess share.
    sortIntoChains orders the items (fibers in id order, segments in index
    order; deterministic, equal keys keep their order) and checks an
    ordered input in O(n) first, the usual case between steps;
    forEachChain visits each run of one fiberId.

Usage
    sortIntoChains(items, [](const item& s) { return chainKey{s.id, s.i}; });
    forEachChain(items, [](const item& s) { return s.id; },
        [&](const label fiberId, const label begin, const label end) {...});

\*---------------------------------------------------------------------------*/

#ifndef fiberChainOrder_H
#define fiberChainOrder_H

#include "label.H"
#include <algorithm>
#include <utility>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- (fiberId, segmentIndex)
typedef std::pair<label, label> chainKey;

//- Order items by key(item), a chainKey
template<class Container, class Key>
void sortIntoChains(Container& items, const Key& key)
{
    using item = typename Container::value_type;
    const auto before = [&key](const item& a, const item& b)
    {
        return key(a) < key(b);
    };
    if (!std::is_sorted(items.begin(), items.end(), before))
    {
        std::stable_sort(items.begin(), items.end(), before);
    }
}


//- Call visit(fiberId, begin, end) for each run [begin, end) of items
//  with one fiberId(item)
template<class Container, class FiberId, class Visit>
void forEachChain
(
    const Container& items,
    const FiberId& fiberId,
    const Visit& visit
)
{
    const label n = label(items.size());
    for (label b = 0; b < n;)
    {
        const label id = fiberId(items[b]);
        label e = b + 1;
        while (e < n && fiberId(items[e]) == id)
        {
            ++e;
        }
        visit(id, b, e);
        b = e;
    }
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
