#pragma once

#include <string>

#include "IO/Config/PlusConfiguration.h"
#include "Simulation/World/WorldConfig.h"

namespace emtrust::world {

// The simulator's settings from a PLUS device-set file: the element
//   <DataCollection><Device Id="EMTrustSimulator" Type="EMTrustSimulator"> … </Device>
// with the children below, each optional, every attribute optional (DefaultWorldConfig() fills
// what is absent; matrices are 16 numbers row-major, vectors space-separated):
//   <Setup EmBodyToTracker= ShaftToShaftBody= EmTrackerToEmBody= />
//   <WorkingVolume MinMm="x y z" MaxMm="x y z"/>
//   <OpticalTracker RateHz= LatencySec= JitterSec= NoisePositionMm= NoiseRotationDeg= />
//   <EmTracker RateHz= LatencySec= JitterSec= NoisePositionMm= NoiseRotationDeg=
//              MaxFitResidual= />
//   <Transducer DiameterMm= BendLengthMm= MaxBendDeg= ShaftToBendBase= TipToBendEnd=
//               TipToTipBody= Shape="arc|hinge|two-sections" ProximalLengthFraction=
//               ProximalBendShare= SlackDeg= />
//   <Plate PointMm="x y z" Normal="x y z" Reflection= />
//   <Rod DiameterMm= LengthMm= PolarizabilityMm3= />
//   <Laparoscope TelescopeAxisPointMm= TelescopeAxis= CameraToLapBody= TelescopeToLapBody=
//                Width= Height= FocalLengthPx="fx fy" PrincipalPointPx="cx cy"
//                Distortion="k1 k2 p1 p2 k3" RateHz= LatencySec= JitterSec= />
//   <Ultrasound Width= Height= PixelSpacingMm="sx sy" ImageToTip= RateHz= LatencySec=
//               JitterSec= />
// Other elements of the file (PlusOpenIGTLinkServer, other devices) are ignored. Throws
// InputError naming the file, line, element and attribute, and what was expected.
WorldConfig ReadWorldConfig(const PlusConfiguration& configuration);

// Whether the file has that device, i.e. describes the simulator.
bool HasSimulatorDevice(const PlusConfiguration& configuration);

// The device element's Id and Type.
inline constexpr const char* kSimulatorDeviceId = "EMTrustSimulator";

}  // namespace emtrust::world
