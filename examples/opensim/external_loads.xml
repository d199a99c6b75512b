<?xml version="1.0" encoding="UTF-8" ?>
<!-- The ground reaction on the prosthetic foot of an mrknee walk (`mrknee simulate
     --set mode=walk`, whose run directory holds loads.sto and motion.mot) as
     OpenSim external loads, e.g. for an InverseDynamicsTool or AnalyzeTool run on
     motion.mot with a gait2392- or Rajagopal-type model (motion.mot's coordinates:
     pelvis_tx, pelvis_ty, hip_flexion_r, knee_angle_r; the prosthesis is the right
     leg). Copy this file into the run directory, or give <datafile> the path of
     its loads.sto.

     The identifiers are the prefixes of loads.sto's columns (OpenSim finds each
     x, y, z triple by prefix): prosthesis_ground_force_vx/vy/vz (N),
     prosthesis_ground_force_px/py/pz (the centre of pressure, m) and
     prosthesis_ground_torque_x/y/z (N m, 0: no moment about the centre of
     pressure in the plane), all in the ground frame.

     mrknee's shank carries the foot rigidly and motion.mot leaves the ankle at
     0, so the foot's body (calcn_r) moves with the shank. mrknee is planar: the
     point's z is the leg's plane (0), the pelvis's midline in OpenSim; a 3-D
     model's right foot is about 8 cm to the side (gait2392's hip_r at z = 0.0835
     m), so the vertical force there adds a frontal-plane moment, and only the
     sagittal results (hip and knee flexion) are comparable. -->
<OpenSimDocument Version="40000">
  <ExternalLoads name="mrknee_prosthesis">
    <objects>
      <ExternalForce name="prosthesis_ground_reaction">
        <applied_to_body>calcn_r</applied_to_body>
        <force_expressed_in_body>ground</force_expressed_in_body>
        <point_expressed_in_body>ground</point_expressed_in_body>
        <force_identifier>prosthesis_ground_force_v</force_identifier>
        <point_identifier>prosthesis_ground_force_p</point_identifier>
        <torque_identifier>prosthesis_ground_torque_</torque_identifier>
      </ExternalForce>
    </objects>
    <groups />
    <datafile>loads.sto</datafile>
  </ExternalLoads>
</OpenSimDocument>
