// SPDX-License-Identifier: Apache-2.0
#pragma once
// hydrosim: electro-hydraulic servo actuators in Simbody multibody models, with the digital
// controllers that drive them. One include for everything a consumer of hydrosim::hydrosim needs;
// each header can also be included alone as <hydrosim/LAYER/NAME.h>.
#include <hydrosim/config.h>

#include <hydrosim/physics/ActuatorParameters.h>
#include <hydrosim/physics/LuGreFriction.h>
#include <hydrosim/physics/EndStops.h>
#include <hydrosim/physics/Fluid.h>
#include <hydrosim/physics/OrificeFlow.h>
#include <hydrosim/physics/ServoValve.h>
#include <hydrosim/physics/SupplyNode.h>
#include <hydrosim/physics/SupplyParameters.h>
#include <hydrosim/physics/TwoChamberCylinder.h>

#include <hydrosim/control/ComposedController.h>
#include <hydrosim/control/Controller.h>
#include <hydrosim/control/ControllerComposition.h>
#include <hydrosim/control/ControllerFactory.h>
#include <hydrosim/control/HydraulicDesignModel.h>
#include <hydrosim/control/PIController.h>
#include <hydrosim/control/Sensor.h>

#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/forces/HydraulicSupply.h>

#include <hydrosim/model/AtanSineTrajectory.h>
#include <hydrosim/model/TableTrajectory.h>
#include <hydrosim/model/BenchSystem.h>
#include <hydrosim/model/ControllerEventHandler.h>

#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/ScenarioSpec.h>

#include <hydrosim/run/BenchMechanism.h>
#include <hydrosim/run/JointFriction.h>
#include <hydrosim/run/PoseAssembly.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/run/MechanismSystem.h>
#include <hydrosim/run/OutputColumns.h>
#include <hydrosim/run/RunObserver.h>
#include <hydrosim/run/ScenarioParts.h>
#include <hydrosim/run/Simulation.h>
#include <hydrosim/run/StaticForces.h>
#include <hydrosim/run/UrdfMechanism.h>

#include <hydrosim/report/MechanismFrameRecorder.h>
#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/report/RunSummary.h>

#if HYDROSIM_HAS_MECHANISM
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/mechanism/UrdfFile.h>

#include <hydrosim/suite/Expectations.h>
#include <hydrosim/suite/JUnitReport.h>
#include <hydrosim/suite/ScenarioSuite.h>

#include <hydrosim/sweep/Sweep.h>
#include <hydrosim/sweep/SweepSpec.h>
#endif
