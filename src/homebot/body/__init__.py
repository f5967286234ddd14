"""The seams of the robot's body: what navigation, the skills and the backends share.

The body's packages are layers (``tests/test_layers.py`` holds them to it)::

    sim       the backends and the simulated body (laser, camera, events, faults)
    nav       skills     algorithms on grids and poses | actions from basic motions
    body      protocols and values both sides meet on (Rig, Camera, NavResult,
              LaserScan, the sim clock, lines of sight)
    robot     the Kejia spec and kinematics (arm, head, base, upper body)

A package imports only packages below it (``nav`` and ``skills`` not each
other); :mod:`homebot.nav.body_view` is navigation's own view of the body it
drives.
"""
