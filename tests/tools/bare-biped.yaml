# Test fixture (tests/tools/no_leftovers.test.cpp): examples/brushless-biped.yaml without the
# constant-power table of belt-input speeds and without a topology-optimized lower leg (no
# section for it, no optimized part; the lower legs are plain printed links). The check must
# say nothing about either.
design:
  name: no-table-biped
  description: >-
    Six-DoF point-foot biped: per leg hip abduction, hip flexion and knee, each a brushless
    outrunner under FOC current control with a two-stage 9:1 HTD 3M timing-belt reduction;
    3D-printed PLA parts at 90 % infill.
  source: example design of the blue toolkit (examples/brushless-biped.yaml), derived from examples/mini-biped.yaml
  # Review fields, printed in the report header (set them per review: --set design.checker="A. Name").
  revision: "1"                 # raise with every change that goes to review
  author: "blue toolkit (example)"
  checker: ""                   # who checked this revision ("" = not yet checked)
  approver: ""                  # who approved it ("" = not yet approved)

environment:
  gravity: 9.81 m/s^2          # the paper's simulation notes -9.80665; 9.81 is within 0.04 %

materials:
  pla_90:
    base: pla
    description: PLA printed at 90 % infill (the paper's parts)
    source: the paper (90 % infill PLA parts); strength values per printed_parts below

requirements:
  max_operating_torque: 2.5 N*m # assumed: this robot's requirement (stance with 130 mm links)
  min_output_speed: 60 rpm      # assumed: this robot's requirement


# --- mass properties (analysis/mass): the parts of each body -----------------------------------
# The paper ships no CAD: each printed part is a parametric solid (or an STL: `mesh: file.stl,
# units: mm`), each purchased part a mass with a shape. Poses are in the body's link frame = the
# modified-DH frame {i} of the joint that moves it (robot: section; r_lower_leg: frame {0} at the stance
# foot, x0 up the lower_leg). Every body lies along +x of its frame: lower_leg and femur, hip brackets
# (hip_offset), pelvis (2 pelvis_half_width between the abduction axes). Every length that
# depends on a link is written from robot.dimensions (`femur - 40 mm`, `lower_leg/2`, ...), so
# changing a link length there moves every part, hole and pose with it. Joint axes are z of the
# frame at x = 0 and, for B and D, y at x = hip_offset. Each actuator (motor, base, belts, bearings)
# sits in the body that houses it: knee and hip-flexion actuators in the femurs (paper, femur
# design: "the actuator located in the thigh and the actuator of the knee"), abduction actuators in
# the pelvis; each output shaft is fixed to the driven body. Not modelled: screws, wiring, a battery
# (the paper does not say the robot carries one).
bodies:
  weight_limit: 150 N             # assumed: the weight the lower legs are sized for
  segments: 48                    # assumed: facets of round parametric solids (volume error ~0.3 %)
  defaults: {material: pla_90, infill: 90 %}   # paper: PLA printed at 90 % infill
  links:
    - name: r_lower_leg
      frame: 0
      description: right (stance) lower_leg, fixed to the world; knee axis at x = 130 mm, point foot at the origin
      parts:
          - {name: lower_leg, solid: {shape: extrusion, rectangle: [lower_leg - foot_length + 2*leg_end_margin, leg_width], holes: [{center: [-(lower_leg - foot_length)/2, 0 mm], diameter: 8 mm}, {center: [(lower_leg - foot_length)/2, 0 mm], diameter: 8 mm}], length: leg_thickness}, pose: {xyz: [(lower_leg + foot_length)/2, 0 mm, 0 mm], rpy: [0 deg, 0 deg, 180 deg]}}  # assumed: printed lower-leg plate
          - {name: foot, solid: {shape: box, size: [foot_length, 20 mm, 10 mm]}, pose: {xyz: [foot_length/2, 0 mm, 0 mm]}}  # assumed: printed foot piece from the lower hole to the point foot, PLA 90 %
          - {name: foot_tip, purchased: {mass: 0.01 kg, shape: point}, pose: {xyz: [0 mm, 0 mm, 0 mm]}}  # assumed: rubber tip at the point foot
          - {name: r_knee_shaft, solid: {shape: cylinder, diameter: 8 mm, length: 60 mm}, material: silver_steel, pose: {xyz: [lower_leg, 0 mm, 0 mm], rpy: [0 deg, 0 deg, 0 deg]}}  # assumed: 8 mm output shaft, fixed to the driven body
    - name: A
      frame: 1
      description: right femur with the right knee and hip-flexion actuators; knee axis at x = 0, hip at 130 mm
      parts:
          - {name: femur_plate_inner, solid: {shape: extrusion, rectangle: [femur + 40 mm, 50 mm], holes: [{center: [-femur/2, 0 mm], diameter: 22 mm}, {center: [femur/2, 0 mm], diameter: 22 mm}], length: 5 mm}, pose: {xyz: [femur/2, 0 mm, -37.5 mm]}}  # assumed: side plate, PLA 90 %
          - {name: femur_plate_outer, solid: {shape: extrusion, rectangle: [femur + 40 mm, 50 mm], holes: [{center: [-femur/2, 0 mm], diameter: 22 mm}, {center: [femur/2, 0 mm], diameter: 22 mm}], length: 5 mm}, pose: {xyz: [femur/2, 0 mm, 37.5 mm]}}  # assumed: side plate, PLA 90 %
          - {name: knee_actuator_motor, purchased: {mass: 0.19 kg, shape: cylinder, diameter: 57 mm, length: 25 mm}, pose: {xyz: [40 mm, 0 mm, 0 mm]}}  # assumed: 5010-class outrunner with its mount, ~0.19 kg, axis along the joint axis
          - {name: knee_actuator_base, solid: {shape: extrusion, rectangle: [70 mm, 50 mm], holes: [{center: [-20 mm, 0 mm], diameter: 22 mm}, {center: [20 mm, 0 mm], diameter: 12 mm}], length: 10 mm}, pose: {xyz: [20 mm, 0 mm, -29 mm]}}  # assumed: printed actuator base (paper fig. MechanicalActuator), PLA 90 %
          - {name: knee_actuator_belts, purchased: {mass: 0.03 kg, shape: point}, pose: {xyz: [20 mm, 0 mm, -30 mm]}}  # assumed: two HTD 3M belts and four pulleys
          - {name: knee_actuator_bearings, purchased: {mass: 0.024 kg, shape: tube, diameter: 22 mm, inner_diameter: 8 mm, length: 14 mm}, pose: {xyz: [0 mm, 0 mm, -40 mm]}}  # assumed: two 608 bearings, 12 g each, at the output axis
          - {name: hip_actuator_motor, purchased: {mass: 0.19 kg, shape: cylinder, diameter: 57 mm, length: 25 mm}, pose: {xyz: [femur - 40 mm, 0 mm, 0 mm]}}  # assumed: 5010-class outrunner with its mount, ~0.19 kg, axis along the joint axis
          - {name: hip_actuator_base, solid: {shape: extrusion, rectangle: [70 mm, 50 mm], holes: [{center: [20 mm, 0 mm], diameter: 22 mm}, {center: [-20 mm, 0 mm], diameter: 12 mm}], length: 10 mm}, pose: {xyz: [femur - 20 mm, 0 mm, -29 mm]}}  # assumed: printed actuator base (paper fig. MechanicalActuator), PLA 90 %
          - {name: hip_actuator_belts, purchased: {mass: 0.03 kg, shape: point}, pose: {xyz: [femur - 20 mm, 0 mm, -30 mm]}}  # assumed: two HTD 3M belts and four pulleys
          - {name: hip_actuator_bearings, purchased: {mass: 0.024 kg, shape: tube, diameter: 22 mm, inner_diameter: 8 mm, length: 14 mm}, pose: {xyz: [femur, 0 mm, -40 mm]}}  # assumed: two 608 bearings, 12 g each, at the output axis
    - name: B
      frame: 2
      description: right hip bracket between the hip-flexion axis (z at x = 0) and the abduction axis (y at x = 40 mm)
      parts:
          - {name: bracket_plate_inner, solid: {shape: extrusion, rectangle: [2*hip_offset, 40 mm], holes: [{center: [-hip_offset/2, 0 mm], diameter: 22 mm}, {center: [hip_offset/2, 0 mm], diameter: 22 mm}], length: 5 mm}, pose: {xyz: [hip_offset/2, 0 mm, -37.5 mm]}}  # assumed: side plate, PLA 90 %
          - {name: bracket_plate_outer, solid: {shape: extrusion, rectangle: [2*hip_offset, 40 mm], holes: [{center: [-hip_offset/2, 0 mm], diameter: 22 mm}, {center: [hip_offset/2, 0 mm], diameter: 22 mm}], length: 5 mm}, pose: {xyz: [hip_offset/2, 0 mm, 37.5 mm]}}  # assumed: side plate, PLA 90 %
          - {name: hip_flexion_shaft, solid: {shape: cylinder, diameter: 8 mm, length: 60 mm}, material: silver_steel, pose: {xyz: [0 mm, 0 mm, 0 mm], rpy: [0 deg, 0 deg, 0 deg]}}  # assumed: 8 mm output shaft, fixed to the driven body
          - {name: abduction_shaft, solid: {shape: cylinder, diameter: 8 mm, length: 60 mm}, material: silver_steel, pose: {xyz: [hip_offset, 0 mm, 0 mm], rpy: [90 deg, 0 deg, 0 deg]}}  # assumed: 8 mm output shaft, fixed to the driven body
    - name: C
      frame: 3
      description: pelvis with both abduction actuators and the electronics; abduction axes at x = 0 and 120 mm
      parts:
          - {name: pelvis_plate_inner, solid: {shape: extrusion, rectangle: [2*pelvis_half_width + 40 mm, 60 mm], holes: [{center: [-pelvis_half_width, 0 mm], diameter: 22 mm}, {center: [pelvis_half_width, 0 mm], diameter: 22 mm}], length: 5 mm}, pose: {xyz: [pelvis_half_width, 20 mm, -37.5 mm]}}  # assumed: side plate, PLA 90 %
          - {name: pelvis_plate_outer, solid: {shape: extrusion, rectangle: [2*pelvis_half_width + 40 mm, 60 mm], holes: [{center: [-pelvis_half_width, 0 mm], diameter: 22 mm}, {center: [pelvis_half_width, 0 mm], diameter: 22 mm}], length: 5 mm}, pose: {xyz: [pelvis_half_width, 20 mm, 37.5 mm]}}  # assumed: side plate, PLA 90 %
          - {name: r_abduction_actuator_motor, purchased: {mass: 0.19 kg, shape: cylinder, diameter: 57 mm, length: 25 mm}, pose: {xyz: [40 mm, 20 mm, 0 mm]}}  # assumed: 5010-class outrunner with its mount, ~0.19 kg, axis along the joint axis
          - {name: r_abduction_actuator_base, solid: {shape: extrusion, rectangle: [70 mm, 50 mm], holes: [{center: [-20 mm, 0 mm], diameter: 22 mm}, {center: [20 mm, 0 mm], diameter: 12 mm}], length: 10 mm}, pose: {xyz: [20 mm, 20 mm, -29 mm]}}  # assumed: printed actuator base (paper fig. MechanicalActuator), PLA 90 %
          - {name: r_abduction_actuator_belts, purchased: {mass: 0.03 kg, shape: point}, pose: {xyz: [20 mm, 20 mm, -30 mm]}}  # assumed: two HTD 3M belts and four pulleys
          - {name: r_abduction_actuator_bearings, purchased: {mass: 0.024 kg, shape: tube, diameter: 22 mm, inner_diameter: 8 mm, length: 14 mm}, pose: {xyz: [0 mm, 20 mm, -40 mm]}}  # assumed: two 608 bearings, 12 g each, at the output axis
          - {name: l_abduction_actuator_motor, purchased: {mass: 0.19 kg, shape: cylinder, diameter: 57 mm, length: 25 mm}, pose: {xyz: [2*pelvis_half_width - 40 mm, 20 mm, 0 mm]}}  # assumed: 5010-class outrunner with its mount, ~0.19 kg, axis along the joint axis
          - {name: l_abduction_actuator_base, solid: {shape: extrusion, rectangle: [70 mm, 50 mm], holes: [{center: [20 mm, 0 mm], diameter: 22 mm}, {center: [-20 mm, 0 mm], diameter: 12 mm}], length: 10 mm}, pose: {xyz: [2*pelvis_half_width - 20 mm, 20 mm, -29 mm]}}  # assumed: printed actuator base (paper fig. MechanicalActuator), PLA 90 %
          - {name: l_abduction_actuator_belts, purchased: {mass: 0.03 kg, shape: point}, pose: {xyz: [2*pelvis_half_width - 20 mm, 20 mm, -30 mm]}}  # assumed: two HTD 3M belts and four pulleys
          - {name: l_abduction_actuator_bearings, purchased: {mass: 0.024 kg, shape: tube, diameter: 22 mm, inner_diameter: 8 mm, length: 14 mm}, pose: {xyz: [2*pelvis_half_width, 20 mm, -40 mm]}}  # assumed: two 608 bearings, 12 g each, at the output axis
          - {name: electronics, purchased: {mass: 0.10 kg, shape: box, size: [60 mm, 50 mm, 30 mm]}, pose: {xyz: [pelvis_half_width, 45 mm, 0 mm]}}  # assumed: controller and six FOC inverter boards, wiring
    - name: D
      frame: 4
      description: left hip bracket between the abduction axis (z at x = 0) and the hip-flexion axis (y at x = 40 mm)
      parts:
          - {name: bracket_plate_inner, solid: {shape: extrusion, rectangle: [2*hip_offset, 40 mm], holes: [{center: [-hip_offset/2, 0 mm], diameter: 22 mm}, {center: [hip_offset/2, 0 mm], diameter: 22 mm}], length: 5 mm}, pose: {xyz: [hip_offset/2, 0 mm, -37.5 mm]}}  # assumed: side plate, PLA 90 %
          - {name: bracket_plate_outer, solid: {shape: extrusion, rectangle: [2*hip_offset, 40 mm], holes: [{center: [-hip_offset/2, 0 mm], diameter: 22 mm}, {center: [hip_offset/2, 0 mm], diameter: 22 mm}], length: 5 mm}, pose: {xyz: [hip_offset/2, 0 mm, 37.5 mm]}}  # assumed: side plate, PLA 90 %
          - {name: abduction_shaft, solid: {shape: cylinder, diameter: 8 mm, length: 60 mm}, material: silver_steel, pose: {xyz: [0 mm, 0 mm, 0 mm], rpy: [0 deg, 0 deg, 0 deg]}}  # assumed: 8 mm output shaft, fixed to the driven body
          - {name: hip_flexion_shaft, solid: {shape: cylinder, diameter: 8 mm, length: 60 mm}, material: silver_steel, pose: {xyz: [hip_offset, 0 mm, 0 mm], rpy: [90 deg, 0 deg, 0 deg]}}  # assumed: 8 mm output shaft, fixed to the driven body
    - name: E
      frame: 5
      description: left femur with the left hip-flexion and knee actuators; hip axis at x = 0, knee at 130 mm
      parts:
          - {name: femur_plate_inner, solid: {shape: extrusion, rectangle: [femur + 40 mm, 50 mm], holes: [{center: [-femur/2, 0 mm], diameter: 22 mm}, {center: [femur/2, 0 mm], diameter: 22 mm}], length: 5 mm}, pose: {xyz: [femur/2, 0 mm, -37.5 mm]}}  # assumed: side plate, PLA 90 %
          - {name: femur_plate_outer, solid: {shape: extrusion, rectangle: [femur + 40 mm, 50 mm], holes: [{center: [-femur/2, 0 mm], diameter: 22 mm}, {center: [femur/2, 0 mm], diameter: 22 mm}], length: 5 mm}, pose: {xyz: [femur/2, 0 mm, 37.5 mm]}}  # assumed: side plate, PLA 90 %
          - {name: hip_actuator_motor, purchased: {mass: 0.19 kg, shape: cylinder, diameter: 57 mm, length: 25 mm}, pose: {xyz: [40 mm, 0 mm, 0 mm]}}  # assumed: 5010-class outrunner with its mount, ~0.19 kg, axis along the joint axis
          - {name: hip_actuator_base, solid: {shape: extrusion, rectangle: [70 mm, 50 mm], holes: [{center: [-20 mm, 0 mm], diameter: 22 mm}, {center: [20 mm, 0 mm], diameter: 12 mm}], length: 10 mm}, pose: {xyz: [20 mm, 0 mm, -29 mm]}}  # assumed: printed actuator base (paper fig. MechanicalActuator), PLA 90 %
          - {name: hip_actuator_belts, purchased: {mass: 0.03 kg, shape: point}, pose: {xyz: [20 mm, 0 mm, -30 mm]}}  # assumed: two HTD 3M belts and four pulleys
          - {name: hip_actuator_bearings, purchased: {mass: 0.024 kg, shape: tube, diameter: 22 mm, inner_diameter: 8 mm, length: 14 mm}, pose: {xyz: [0 mm, 0 mm, -40 mm]}}  # assumed: two 608 bearings, 12 g each, at the output axis
          - {name: knee_actuator_motor, purchased: {mass: 0.19 kg, shape: cylinder, diameter: 57 mm, length: 25 mm}, pose: {xyz: [femur - 40 mm, 0 mm, 0 mm]}}  # assumed: 5010-class outrunner with its mount, ~0.19 kg, axis along the joint axis
          - {name: knee_actuator_base, solid: {shape: extrusion, rectangle: [70 mm, 50 mm], holes: [{center: [20 mm, 0 mm], diameter: 22 mm}, {center: [-20 mm, 0 mm], diameter: 12 mm}], length: 10 mm}, pose: {xyz: [femur - 20 mm, 0 mm, -29 mm]}}  # assumed: printed actuator base (paper fig. MechanicalActuator), PLA 90 %
          - {name: knee_actuator_belts, purchased: {mass: 0.03 kg, shape: point}, pose: {xyz: [femur - 20 mm, 0 mm, -30 mm]}}  # assumed: two HTD 3M belts and four pulleys
          - {name: knee_actuator_bearings, purchased: {mass: 0.024 kg, shape: tube, diameter: 22 mm, inner_diameter: 8 mm, length: 14 mm}, pose: {xyz: [femur, 0 mm, -40 mm]}}  # assumed: two 608 bearings, 12 g each, at the output axis
    - name: F
      frame: 6
      description: left (swing) lower_leg; knee axis at the origin, point foot at x = 130 mm
      parts:
          - {name: lower_leg, solid: {shape: extrusion, rectangle: [lower_leg - foot_length + 2*leg_end_margin, leg_width], holes: [{center: [-(lower_leg - foot_length)/2, 0 mm], diameter: 8 mm}, {center: [(lower_leg - foot_length)/2, 0 mm], diameter: 8 mm}], length: leg_thickness}, pose: {xyz: [(lower_leg - foot_length)/2, 0 mm, 0 mm], rpy: [0 deg, 0 deg, 0 deg]}}  # assumed: printed lower-leg plate
          - {name: foot, solid: {shape: box, size: [foot_length, 20 mm, 10 mm]}, pose: {xyz: [lower_leg - foot_length/2, 0 mm, 0 mm]}}  # assumed: printed foot piece from the lower hole to the point foot, PLA 90 %
          - {name: foot_tip, purchased: {mass: 0.01 kg, shape: point}, pose: {xyz: [lower_leg, 0 mm, 0 mm]}}  # assumed: rubber tip at the point foot
          - {name: l_knee_shaft, solid: {shape: cylinder, diameter: 8 mm, length: 60 mm}, material: silver_steel, pose: {xyz: [0 mm, 0 mm, 0 mm], rpy: [0 deg, 0 deg, 0 deg]}}  # assumed: 8 mm output shaft, fixed to the driven body

# --- dynamics (analysis/dynamics): chain, motors, driver, control, trajectories ---------------
# World frame W: origin at the right (stance) foot's contact point, x to the robot's right,
# y forward, z up (gravity along -z). The right lower_leg is fixed to W (the paper's model pins the
# stance foot); q = [θ1 … θ6] = r_knee, r_hip_flexion, r_hip_abduction, l_hip_abduction,
# l_hip_flexion, l_knee (the paper's order). Body X (A..F) is the body moved by joint X and
# carries that joint's modified-DH frame {i}. Flexion axes are along +x_W, abduction axes
# along +y_W in the standing posture (as the paper's ω_A … ω_F add θ̇1, θ̇2, θ̇5, θ̇6 about one
# axis and θ̇3, θ̇4 about another). Signs that follow: θ1 > 0 flexes the right knee, θ2 > 0
# extends the right hip, θ3 > 0 abducts the right hip, θ4 > 0 abducts the left hip, θ5 > 0
# flexes the left hip, θ6 < 0 flexes the left knee.
robot:
  dimensions:                       # every link length, stated once: the DH chain, the parts' poses, the lower_leg's
                                    # domain and holes, the tool point and the femur stress lever are written from these
    femur: 0.13 m                   # assumed: hip-flexion axis to knee axis; the paper prints no link lengths
    lower_leg: 0.13 m                    # assumed: knee axis to the point foot
    hip_offset: 0.04 m              # assumed: hip-abduction axis to hip-flexion axis
    pelvis_half_width: 0.06 m       # assumed: pelvis centre to each abduction axis
    foot_length: 40 mm              # assumed: printed foot piece, point foot to the lower_leg's lower hole
    leg_width: 50 mm               # assumed: no lower_leg dimensions in the paper; a 40 mm wide printed link
    leg_thickness: 16 mm           # assumed: lower_leg plate thickness
    leg_end_margin: 15 mm          # assumed: lower_leg material beyond each hole centre
  base_frame:                       # DH frame {0} in W: x0 up the stance lower_leg, z0 along the knee axis
    origin: [0 m, 0 m, 0 m]
    x_axis: [0, 0, 1]
    z_axis: [1, 0, 0]
  base_body: r_lower_leg
  tool: {name: l_foot, position: [lower_leg, 0 m, 0 m]}     # the left point foot in frame {6}
  # each joint may name its own motor (a map as in motor:); joints without one use the motor: section's
  joints:                           # modified DH (paper eq. GeneralDenavit): a, alpha of frame i-1; d, theta offset of joint i
    - {name: r_knee,          body: A, a: lower_leg,        alpha: 0 deg,  d: 0 m, theta_offset: 0 deg,   lower: 0 deg,    upper: 120 deg}  # assumed limits: knee flexion range of a printed knee; the paper gives none
    - {name: r_hip_flexion,   body: B, a: femur,       alpha: 0 deg,  d: 0 m, theta_offset: 0 deg,   lower: -90 deg,  upper: 30 deg}   # assumed limits: 90 deg flexion, 30 deg extension
    - {name: r_hip_abduction, body: C, a: hip_offset,  alpha: 90 deg, d: 0 m, theta_offset: -90 deg, lower: -45 deg,  upper: 45 deg}   # assumed limits
    - {name: l_hip_abduction, body: D, a: 2*pelvis_half_width, alpha: 0 deg, d: 0 m, theta_offset: -90 deg, lower: -45 deg, upper: 45 deg}   # assumed limits
    - {name: l_hip_flexion,   body: E, a: hip_offset,  alpha: 90 deg, d: 0 m, theta_offset: 0 deg,   lower: -30 deg,  upper: 90 deg}   # assumed limits
    - {name: l_knee,          body: F, a: femur,       alpha: 0 deg,  d: 0 m, theta_offset: 0 deg,   lower: -120 deg, upper: 0 deg}    # assumed limits
  standing:                         # assumed: slightly bent knees, pelvis level (the paper's "stand-up position" has no angles)
    r_knee: 5 deg
    r_hip_flexion: -5 deg
    l_hip_flexion: 5 deg
    l_knee: -5 deg
  damping: 0.05 N*m*s/rad           # assumed: viscous β at each joint (the paper's Q = τ - β q̇ gives no value)
  joint_limit:                      # joint limits as stiff spring-dampers in the simulation
    stiffness: 200 N*m/rad          # assumed: 1.5 N*m of gravity load compresses it by < 0.5 deg
    damping: 2 N*m*s/rad            # assumed
  bodies:                           # fallback link inertials until the mass-properties extractor's values are passed in;
                                    # in each body's link frame (DH frame of its joint), inertia about the COM (tensor form, ixy = -∫xy dm)
    A: {mass: 0.68 kg, com: [0.10 m, 0 m, 0 m],    inertia: {ixx: 3.457e-4 kg*m^2, iyy: 2.471e-3 kg*m^2, izz: 2.408e-3 kg*m^2, ixy: 0 kg*m^2, ixz: 0 kg*m^2, iyz: 0 kg*m^2}}  # assumed: right femur + knee and hip-flexion actuators (2 x 0.3 kg) as a 200 x 50 x 60 mm box
    B: {mass: 0.05 kg, com: [0.02 m, 0 m, 0 m],    inertia: {ixx: 1.333e-5 kg*m^2, iyy: 1.333e-5 kg*m^2, izz: 1.333e-5 kg*m^2, ixy: 0 kg*m^2, ixz: 0 kg*m^2, iyz: 0 kg*m^2}}  # assumed: right hip bracket, 40 mm cube
    C: {mass: 0.75 kg, com: [0.08 m, 0.02 m, 0 m], inertia: {ixx: 6.25e-4 kg*m^2,  iyy: 2.9e-3 kg*m^2,   izz: 2.725e-3 kg*m^2, ixy: 0 kg*m^2, ixz: 0 kg*m^2, iyz: 0 kg*m^2}}  # assumed: pelvis + both abduction actuators, 200 x 60 x 80 mm box centred 20 mm above the abduction axes
    D: {mass: 0.05 kg, com: [0.02 m, 0 m, 0 m],    inertia: {ixx: 1.333e-5 kg*m^2, iyy: 1.333e-5 kg*m^2, izz: 1.333e-5 kg*m^2, ixy: 0 kg*m^2, ixz: 0 kg*m^2, iyz: 0 kg*m^2}}  # assumed: left hip bracket
    E: {mass: 0.68 kg, com: [0.10 m, 0 m, 0 m],    inertia: {ixx: 3.457e-4 kg*m^2, iyy: 2.471e-3 kg*m^2, izz: 2.408e-3 kg*m^2, ixy: 0 kg*m^2, ixz: 0 kg*m^2, iyz: 0 kg*m^2}}  # assumed: left femur + two actuators
    F: {mass: 0.06 kg, com: [0.08 m, 0 m, 0 m],    inertia: {ixx: 9.0e-6 kg*m^2,   iyy: 2.045e-4 kg*m^2, izz: 2.045e-4 kg*m^2, ixy: 0 kg*m^2, ixz: 0 kg*m^2, iyz: 0 kg*m^2}}  # assumed: printed PLA lower leg

motor:
  type: bldc                        # brushless, no internal gearbox: the reduction is the belt stages'
  model: custom
  kv: 300 rpm/V                     # assumed: a 300 rpm/V outrunner (no-load speed = KV x bus voltage)
  torque_constant: 0.0276 N*m/A     # assumed: per ampere of q-axis current amplitude, 3/2 x (1/KV)/sqrt(3) for a sinusoidal winding (8.27/KV)
  phase_resistance: 0.2 ohm         # assumed: measured line to line (0.1 ohm per phase, wye)
  phase_inductance: 0.12 mH         # assumed: line to line
  winding_convention: line_to_line  # the convention the two values above are measured in
  pole_pairs: 7                     # assumed: 14 magnet poles (12N14P outrunner)
  rotor_inertia: 6e-5 kg*m^2        # assumed: 57 mm outrunner bell
  thermal:                          # first-order winding model, winding to ambient
    thermal_resistance: 5 K/W       # assumed: outrunner without forced cooling
    time_constant: 60 s             # assumed
    ambient_temperature: 25 degC    # assumed: indoor lab
    max_winding_temperature: 120 degC  # assumed: class-B enamel with margin
  # winding_resistance defaults to the phase resistance at 25 degC (reference_temperature)

driver:
  type: foc                         # current-controlled three-phase inverter (SVPWM)
  model: FOC inverter (example)
  bus_voltage: 24 V                 # assumed: a 6S LiPo battery, nominal
  current_limit: 12 A               # assumed: peak phase current the current loop allows
  continuous_current: 12 A          # assumed: the inverter's continuous rating

control:
  type: joint_pd                    # joint PD with inverse-dynamics feed-forward along the reference
  kp: 30 N*m/rad                    # assumed: every joint
  kd: 1 N*m*s/rad                   # assumed: every joint
  period: 1 ms                      # assumed: 1 kHz control rate
  compensate_damping: true          # the feed-forward adds the viscous β q̇d
  tracking_tolerance: 2 deg         # assumed: largest acceptable tracking error

trajectories:
  zero_input:
    duration: 20 s                  # assumed: long enough for the swing leg to settle (the paper's figure has no time axis)
  tracking:
    - name: hip_sweep
      description: swing-hip flexion sweep of +-30 deg, as the paper's hip-encoder experiment
      duration: 4 s
      joints:
        l_hip_flexion: {amplitude: 30 deg, period: 2 s}   # paper: 30 to -30 deg; assumed period
    - name: squat
      description: knees and hips bend 30 deg and back, keeping the pelvis level and the swing foot over the ground
      duration: 4 s
      joints:                       # q = standing + 15 deg (1 - cos(pi t)); assumed depth and period
        r_knee:        {offset: 15 deg,  amplitude: -15 deg, period: 2 s, phase: 90 deg}
        r_hip_flexion: {offset: -15 deg, amplitude: 15 deg,  period: 2 s, phase: 90 deg}
        l_hip_flexion: {offset: 15 deg,  amplitude: -15 deg, period: 2 s, phase: 90 deg}
        l_knee:        {offset: -15 deg, amplitude: 15 deg,  period: 2 s, phase: 90 deg}
    - name: joint_sines
      description: a sinusoid in every joint at once, each with its own amplitude and period
      duration: 5 s
      joints:                       # assumed amplitudes and periods
        r_knee:          {offset: 20 deg,  amplitude: 15 deg, period: 2.0 s}
        r_hip_flexion:   {amplitude: 20 deg, period: 1.6 s}
        r_hip_abduction: {amplitude: 10 deg, period: 2.4 s}
        l_hip_abduction: {amplitude: 10 deg, period: 2.0 s}
        l_hip_flexion:   {amplitude: 25 deg, period: 1.2 s}
        l_knee:          {offset: -25 deg, amplitude: 20 deg, period: 1.4 s}

# The actuator's two-stage 3:1 HTD 3M timing-belt reduction (9:1 per joint), loaded by the dynamics.
transmission:
  stages:
    - name: stage1
      pitch: HTD-3M             # assumed: HTD 3 mm belts
      belt: 240-3M              # assumed: 80 teeth
      driver_teeth: 15          # assumed: 3:1
      driven_teeth: 45          # assumed: 3:1
      efficiency: 98 %          # assumed: a typical timing-belt stage
      installation_factor: 0.6  # assumed: installed span tension 0.6 Te
      belt_width: 9 mm          # assumed: stock HTD 3M width
    - name: stage2
      pitch: HTD-3M             # assumed: as stage1
      belt: 240-3M              # assumed: 80 teeth
      driver_teeth: 15          # assumed: 3:1
      driven_teeth: 45          # assumed: 3:1
      efficiency: 98 %          # assumed: a typical timing-belt stage
      installation_factor: 0.6  # assumed: as stage1
      belt_width: 15 mm         # assumed: stock HTD 3M width (the output stage carries 3x the torque)
  transmission_shaft:           # paper: "Transmission axis design", silver steel, ASME-elliptic
    material: silver_steel      # paper: machined in silver steel
    finish: ground              # assumed: silver steel is supplied as precision-ground bar
    reliability: 99 %           # assumed: Shigley's usual reliability goal for shaft examples
    required_safety_factor: 2   # assumed: the paper's fs = 2 (1/fs^2 = 1/4) of its printed-part checks
    torque: reversing           # assumed: the joints swing both ways (the paper's hip moves +-30 deg)
    max_bearing_slope: 0.001 rad  # assumed: deep-groove ball bearings, lower end of Shigley Table 7-2
    critical_speed_factor: 2    # assumed: first critical speed at least twice the running speed
    sections:
      - {length: 22 mm, diameter: 10 mm}   # assumed: bearing seat + pulley hub
      - {length: 8 mm, diameter: 12 mm}    # assumed: collar between the pulleys
      - {length: 22 mm, diameter: 10 mm}   # assumed: pulley hub + bearing seat
    notches:
      - {at: 22 mm, kind: shoulder, fillet_radius: 0.3 mm}  # assumed: 0.3 mm fillet at the collar
      - {at: 30 mm, kind: shoulder, fillet_radius: 0.3 mm}  # assumed: as above
    bearings: [3 mm, 49 mm]     # assumed: 6 mm wide bearings (e.g. 626) at the shaft ends
    pulleys:
      - {stage: stage1, side: driven, at: 13 mm, toward: 0 deg, mass: 15 g}  # assumed: HTD 3M aluminium pulley, motor on the same side as the output (belt pulls add: conservative)
      - {stage: stage2, side: driver, at: 39 mm, toward: 0 deg, mass: 15 g}  # assumed: HTD 3M aluminium pulley
  internal_shaft:               # paper: "Internal axis design", hollow, PLA 90 % infill, T_a equation
    material: pla_90            # paper: PLA printed at 90 % infill
    endurance_limit: 15 MPa     # assumed: fully reversed fatigue strength of printed PLA at 1e6 cycles, about a third of its Sut
    required_safety_factor: 2   # assumed: the paper's fs = 2
    torque: reversing           # paper: its equation sizes for an alternating torque T_a
    max_bearing_slope: 0.001 rad  # assumed: as the transmission shaft
    critical_speed_factor: 2    # assumed
    sections:
      - {length: 12 mm, diameter: 26 mm, bore: 8 mm}  # assumed: hollow printed shaft
      - {length: 12 mm, diameter: 32 mm, bore: 8 mm}  # assumed: hub carrying the 40T pulley
      - {length: 12 mm, diameter: 26 mm, bore: 8 mm}  # assumed
    notches:
      - {at: 12 mm, kind: shoulder, fillet_radius: 1 mm}  # assumed: printed 1 mm fillets
      - {at: 24 mm, kind: shoulder, fillet_radius: 1 mm}  # assumed
    bearings: [4 mm, 32 mm]     # assumed
    pulleys:
      - {stage: stage2, side: driven, at: 18 mm, toward: 180 deg, mass: 30 g}  # assumed: 45T HTD 3M pulley, pulled toward the transmission shaft
    output_at: 0 mm             # assumed: the joint flange at the left end takes the output torque

# Printed-part checks (paper, "Base design" and "Thigh Design"), inputs as printed.
printed_parts:
  base:
    title: Actuator base, motor support
    material: pla_90            # paper: PLA, 90 % infill
    strength: 25 MPa            # assumed: printed PLA, below its fatigue strength
    safety_factor: 2            # paper: 1/fs^2 = 1/4
    bending_lever: 25 mm        # assumed: belt line to the base's clamped edge
    section_modulus: 8.333e-7 m^3  # assumed: 50 mm wide x 10 mm thick plate, b h^2 / 6
    kf: 1.45                    # paper: the factor 1.45 in its base equation
    load_from_belt: stage1      # assumed: the motor support carries the stage-1 belt pull on the motor pulley
  femur:
    title: Femur, lower section change
    material: pla_90            # paper: PLA, 90 % infill
    strength: 60 MPa            # paper: 60 MPa in its femur equation
    safety_factor: 2            # paper: 1/fs^2 = 1/4
    axial_force: 57.5 N         # paper: 57.5 N in its equation (its text says 13 N)
    area: 2.4e-4 m^2            # paper
    bending_lever: femur - 10 mm  # assumed: split of the paper's 190x10^-5 (m^2) = L c into L = 190 mm (the femur less 10 mm to the section change), c = 10 mm
    fibre_distance: 10 mm       # assumed: see bending_lever
    second_moment: 7.246e-9 m^4 # paper
    design_force: 110 N         # paper: "a maximum bending force of 110 N was selected"

# Bench tests of the built robot (`blue fit` reads the same logs): each log is overlaid on the
# simulated bench test in the review and fitted; `apply: true` puts the identified values into
# the motor verdict (the report says which). The paper gives no log data, so BLUE lists none:
# tests:
#   - log: bench/hip.csv          # t_s, l_hip_flexion_deg, l_hip_flexion_V (relative to this file)
#     joint: l_hip_flexion
#     fit: [damping, friction]    # damping, friction, rotor_inertia, torque_constant
#     apply: true
