# Requirements for the DECam hexapod, as far as the note (G. Gutierrez and A. Stefanik, "The math
# of the hexapod system", Fermilab 2008) gives them, with every other value a labelled assumption.
# The tolerances are the RFI's ("Request for Information (RFI). DECam Position Adjustment System",
# R. French Leger, D. McGinnis, A. Stefanik, July 12, 2007, Revision 2), as the note quotes them in
# Section 4. Replace each assumption with the specification's value when it is known.
name: DECam RFI (Rev. 2, 2007) with stated assumptions
source: Gutierrez & Stefanik (2008), Sections 3-5, quoting the DECam RFI Rev. 2
plane: focal_plane
orientations:
  source: note
  basis: "Section 3: rotated 0-90 deg about y and 0-360 deg about the camera axis covers all orientations"
  zenith_angle: [0 deg, 90 deg]
  rotation: [0 deg, 360 deg]
tolerances:           # +- half widths at the focal plane
  source: rfi
  basis: "RFI Rev. 2 via the note, Section 4: x = y = +-25 um, z = +-5 um, theta_x = theta_y = +-1 arcsec"
  x: 25 um
  y: 25 um
  z: 5 um
  theta_x: 1 arcsec
  theta_y: 1 arcsec
actuator:
  source: assumption
  basis: "step: the note's conclusion (Section 4, 'an actuator resolution of 3 micrometers is enough'); rating: assumed 25 kN, about 1.4 times the largest load of the note's configuration 2"
  step: 3 um
  load_rating: 25 kN
range_of_motion:      # about the focal plane
  source: assumption
  basis: "assumed: +-5 mm lateral, +-10 mm focus (the note's Figure 9 move), +-400 arcsec tip/tilt (the small-angle limit of Appendix A.1)"
  x: 5 mm
  y: 5 mm
  z: 10 mm
  theta_x: 400 arcsec
  theta_y: 400 arcsec
stroke:
  source: assumption
  basis: "assumed: +-15 mm of actuator travel about the nominal length"
  change: [-15 mm, 15 mm]
joint_cone:
  source: assumption
  basis: "assumed: flexure joints mounted along the nominal legs, +-3 deg"
  half_angle: 3 deg
  axes: nominal_leg
clearance:
  source: assumption
  basis: "assumed: actuator bodies 100 mm in diameter, 10 mm least gap"
  leg_diameter: 100 mm
  min_gap: 10 mm
conditioning:
  source: assumption
  basis: "assumed: a Jacobian condition number of at most 50 at the focal plane"
  max_condition: 50
deflection:
  source: note
  basis: "Section 5: the deflection exceeds the tolerances by an order of magnitude, so an active loop near the focal plane corrects it; the correction must fit in the range of motion"
  corrected: true
focus_move:
  source: note
  basis: "Section 5 and Figure 9: a 10 mm focus move must stay within the RFI tolerances"
  distance: 10 mm
first_mode:
  source: assumption
  basis: "assumed: the first eigenfrequency above 20 Hz (the payload inertia is itself an assumption of the design file)"
  min_frequency: 20 Hz
