name: a joint binding given as a torque without its lever arm
source: test
tolerances: {source: rfi, basis: "RFI", x: 25 um}
actuator: {source: rfi, basis: "RFI", step: 3 um}
joint_binding:
  source: spec
  basis: "flexure breakaway torque"
  breakaway_torque: 15 N m
