// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a valve-and-cylinder's hydraulic power goes at one instant [W] (docs/design/circuits.md
// "Energy"), every pressure measured from the tank Pr. With p~ = P - Pr, the chambers' equations
// (physics/TwoChamberCylinder.h) times p~1 and p~2 and the valve's lands give exactly
//   p~s Q_S = valve + leakage + rod + chambers
// where Q_S is what the valve draws from the supply at Ps. No state.
namespace hydrosim {

struct ActuatorPowers {
    // The four lands' throttling, sum of |Q| |dp| over the lands that pass flow (>= 0).
    double valveLoss_W = 0;
    // Ci (P1 - P2)^2 + Ce (P1 p~1 + P2 p~2): across the piston and out to the drain (>= 0).
    double leakageLoss_W = 0;
    // (p~1 A1 - p~2 A2) s': the pressures' work on the rod, extending positive.
    double rod_W = 0;
    // p~1 (V1/b1) P1' + p~2 (V2/b2) P2': what the oil's compression stores in the chambers.
    double chamberStorage_W = 0;
};

} // namespace hydrosim
