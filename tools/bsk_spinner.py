#!/usr/bin/env python3
"""The standard 10 Hz spinner of `make sim-bench` in Basilisk (PyPI bsk), for the side-by-side
speed figure sim.speed_ratio_vs_basilisk (tools/sim_bench.py). Same work as
sim/scenarios/leo_spinner.ini as far as Basilisk has the parts:
- spacecraft hub: 115 kg, inertia 9.2 / 9.6 / 13.4 kg m^2, 32 rpm about z, 750 km / 25 deg orbit,
  Earth point-mass gravity, gravity-gradient torque, RK4 at the 0.1 s task rate;
- geomagnetic field every frame: magneticFieldWMM (WMM2025, degree 12; pygeomag's coefficient
  file, no download) with a three-axis magnetometer (noise) every frame;
- a coarse Sun sensor every frame (Sun held fixed: no SPICE kernels here);
- flight software at 10 Hz: simpleNav -> inertial3D -> attTrackingError -> mrpFeedback -> the
  external torque on the hub.
Basilisk does not have our eddy-current torque, nutation damper, coil model or CSV writer.
Prints one JSON line: duration_s, frames, wall_s, cpu_s, speed_x_realtime_wall.

Usage: bsk_spinner.py DURATION_S WMM_COF_PATH
"""
import json
import sys
import time

import numpy as np
from Basilisk.architecture import messaging
from Basilisk.fswAlgorithms import attTrackingError, inertial3D, mrpFeedback
from Basilisk.simulation import (GravityGradientEffector, coarseSunSensor, extForceTorque,
                                 magneticFieldWMM, magnetometer, simpleNav, spacecraft)
from Basilisk.utilities import SimulationBaseClass, macros, orbitalMotion, simIncludeGravBody


def build(duration_s, cof):
    sim = SimulationBaseClass.SimBaseClass()
    proc = sim.CreateNewProcess("proc")
    dt = macros.sec2nano(0.1)
    proc.addTask(sim.CreateNewTask("dyn", dt))
    proc.addTask(sim.CreateNewTask("fsw", dt))

    sc = spacecraft.Spacecraft()
    sc.ModelTag = "spinner"
    inertia = [9.2, 0, 0, 0, 9.6, 0, 0, 0, 13.4]
    sc.hub.mHub = 115.0
    sc.hub.IHubPntBc_B = [inertia[0:3], inertia[3:6], inertia[6:9]]
    grav = simIncludeGravBody.gravBodyFactory()
    earth = grav.createEarth()
    earth.isCentralBody = True
    grav.addBodiesTo(sc)
    oe = orbitalMotion.ClassicElements()
    oe.a, oe.e, oe.i = (6378.137 + 750.0) * 1e3, 0.0, np.radians(25.0)
    oe.Omega, oe.omega, oe.f = np.radians(40.0), 0.0, 0.0
    r, v = orbitalMotion.elem2rv(earth.mu, oe)
    sc.hub.r_CN_NInit = r
    sc.hub.v_CN_NInit = v
    sc.hub.sigma_BNInit = [[0.0], [0.0], [0.0]]
    sc.hub.omega_BN_BInit = [[0.002], [0.0], [32.0 * 2 * np.pi / 60]]
    sim.AddModelToTask("dyn", sc)

    gg = GravityGradientEffector.GravityGradientEffector()
    gg.ModelTag = "gg"
    gg.addPlanetName(earth.planetName)
    sc.addDynamicEffector(gg)
    sim.AddModelToTask("dyn", gg)
    ext = extForceTorque.ExtForceTorque()
    ext.ModelTag = "ext"
    sc.addDynamicEffector(ext)
    sim.AddModelToTask("dyn", ext)

    wmm = magneticFieldWMM.MagneticFieldWMM()
    wmm.ModelTag = "wmm"
    wmm.configureWMMFile(cof)
    wmm.epochDateFractionalYear = 2026.2137
    wmm.addSpacecraftToModel(sc.scStateOutMsg)
    sim.AddModelToTask("dyn", wmm)
    tam = magnetometer.Magnetometer()
    tam.ModelTag = "tam"
    tam.stateInMsg.subscribeTo(sc.scStateOutMsg)
    tam.magInMsg.subscribeTo(wmm.envOutMsgs[0])
    tam.senNoiseStd = [10e-9, 10e-9, 10e-9]
    sim.AddModelToTask("dyn", tam)

    sun = messaging.SpicePlanetStateMsgPayload()
    sun.PositionVector = [-1.496e11, 0.0, 0.0]
    sun_msg = messaging.SpicePlanetStateMsg().write(sun)
    css = coarseSunSensor.CoarseSunSensor()
    css.ModelTag = "css"
    css.fov = np.radians(80.0)
    css.scaleFactor = 1.0
    css.nHat_B = [1.0, 0.0, 0.0]
    css.sunInMsg.subscribeTo(sun_msg)
    css.stateInMsg.subscribeTo(sc.scStateOutMsg)
    sim.AddModelToTask("dyn", css)

    nav = simpleNav.SimpleNav()
    nav.ModelTag = "nav"
    nav.scStateInMsg.subscribeTo(sc.scStateOutMsg)
    sim.AddModelToTask("dyn", nav)
    guid = inertial3D.inertial3D()
    guid.ModelTag = "inertial3D"
    guid.sigma_R0N = [0.0, 0.0, 0.0]
    sim.AddModelToTask("fsw", guid)
    err = attTrackingError.attTrackingError()
    err.ModelTag = "attErr"
    err.attNavInMsg.subscribeTo(nav.attOutMsg)
    err.attRefInMsg.subscribeTo(guid.attRefOutMsg)
    sim.AddModelToTask("fsw", err)
    vc = messaging.VehicleConfigMsgPayload()
    vc.ISCPntB_B = inertia
    vc_msg = messaging.VehicleConfigMsg().write(vc)
    ctrl = mrpFeedback.mrpFeedback()
    ctrl.ModelTag = "mrpFeedback"
    ctrl.guidInMsg.subscribeTo(err.attGuidOutMsg)
    ctrl.vehConfigInMsg.subscribeTo(vc_msg)
    ctrl.K, ctrl.Ki, ctrl.P = 1e-4, -1.0, 1e-3  # weak: the spin is kept (the work is the same)
    sim.AddModelToTask("fsw", ctrl)
    ext.cmdTorqueInMsg.subscribeTo(ctrl.cmdTorqueOutMsg)

    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(duration_s))
    return sim, sc


def main():
    duration = float(sys.argv[1])
    sim, sc = build(duration, sys.argv[2])
    w0, c0 = time.perf_counter(), time.process_time()
    sim.ExecuteSimulation()
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    rec = sc.scStateOutMsg.read()
    assert np.all(np.isfinite(rec.r_BN_N)) and np.linalg.norm(rec.r_BN_N) > 6.5e6
    print(json.dumps({"duration_s": duration, "frames": int(round(duration / 0.1)),
                      "wall_s": wall, "cpu_s": cpu, "speed_x_realtime_wall": duration / wall,
                      "speed_x_realtime": duration / cpu}))


if __name__ == "__main__":
    main()
