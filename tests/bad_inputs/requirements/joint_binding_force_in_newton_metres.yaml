name: a breakaway force in torque units
source: test
tolerances: {source: rfi, basis: "RFI", x: 25 um}
actuator: {source: rfi, basis: "RFI", step: 3 um}
joint_binding:
  source: spec
  basis: "flexure breakaway"
  breakaway_force: 15 N m
