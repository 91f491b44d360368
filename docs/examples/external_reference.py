"""Drives the vehicle FMU's external reference from Python, one
communication step at a time: scenario = external, and before each
fmi2DoStep the inputs x_ref, y_ref and their first four time derivatives
at the step's start, here from a guidance of our own (accelerate from rest
along x, then turn onto a circle). The FMU extends them over the step by
their quartic Taylor polynomial (docs/external-reference.md).

    python docs/examples/external_reference.py dist/AuvTracking.fmu [out.csv]

prints the largest position error after the start and, with a second
argument, writes t, x, y, x_d, y_d every step to that CSV file.
"""

import csv
import math
import sys

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

# The inputs, in the order guidance() returns them.
INPUTS = ["x_ref", "y_ref", "vx_ref", "vy_ref", "ax_ref", "ay_ref", "jx_ref", "jy_ref", "sx_ref", "sy_ref"]
EXTERNAL = 9  # the value of `scenario` that reads the reference from INPUTS


def guidance(t, accel=0.02, accel_time=50.0, radius=25.0, rate=0.04):
    """The reference at time t (s) and its first four derivatives, in the
    order of INPUTS (m, m/s, m/s2, m/s3, m/s4): x = accel t^2 / 2 until
    accel_time, then a circle of `radius` turned at `rate` (rad/s,
    positive towards -y) at the speed reached, accel * accel_time."""
    if t < accel_time:
        return [0.5 * accel * t * t, 0.0, accel * t, 0.0, accel, 0.0, 0.0, 0.0, 0.0, 0.0]
    s, c = math.sin(rate * (t - accel_time)), math.cos(rate * (t - accel_time))
    x0 = 0.5 * accel * accel_time**2
    r1, r2, r3, r4 = radius * rate, radius * rate**2, radius * rate**3, radius * rate**4
    return [radius * s + x0, radius * c - radius, r1 * c, -r1 * s, -r2 * s, -r2 * c, -r3 * c, r3 * s, r4 * s, r4 * c]


def run(fmu_path, t_end=200.0, h=0.01, reference=guidance):
    """Runs the FMU to t_end (s) by steps of h (s) with the inputs from
    reference(t) at each step's start; rows of t, x, y, x_d, y_d, pos_error."""
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu_path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="auv")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setInteger([vr["scenario"]], [EXTERNAL])
    inputs = [vr[n] for n in INPUTS]
    fmu.setReal(inputs, reference(0.0))  # the start is on this reference
    fmu.exitInitializationMode()
    outputs = [vr[n] for n in ("x", "y", "x_d", "y_d", "pos_error")]
    rows = []
    for n in range(round(t_end / h)):
        t = n * h
        fmu.setReal(inputs, reference(t))
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append([(n + 1) * h, *fmu.getReal(outputs)])
    fmu.terminate()
    fmu.freeInstance()
    return rows


if __name__ == "__main__":
    rows = run(sys.argv[1])
    print(f"largest position error after 60 s: {max(r[5] for r in rows if r[0] >= 60.0):.3e} m")
    if len(sys.argv) > 2:
        with open(sys.argv[2], "w", newline="") as f:
            out = csv.writer(f)
            out.writerow(["t", "x", "y", "x_d", "y_d", "pos_error"])
            out.writerows(rows)
