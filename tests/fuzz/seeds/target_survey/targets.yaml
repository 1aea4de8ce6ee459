# Simulated by hexapod simulate-metrology from configs/decam-configuration-2.yaml
# seed 11; poses in +-20 mm and +-1 deg about the motion plate; joint errors 0.5 mm, offset errors 1 mm, gain errors 0 (1 sigma); noise 1 um on readings; 4 targets on the motion plate's circle, 3 base targets, noise 10 um per coordinate; tracker frame 2500 mm, -800 mm, 400 mm, 0 deg, 0 deg, 30 deg
# frames (truth; x, y, z, rx, ry, rz with R = Rx Ry Rz): base_T_tracker 2500 mm, -800 mm, 400 mm, 0 deg, 0 deg, 30 deg
# design: configs/decam-configuration-2.yaml sha256 0990f71dbfa0dbe3874e9ac8ba35d40694263696a2b237d03f09d961ef5e1532
# hexapod 0.1.0, revision 64f1917
platform_targets:
  T1: [612.500000000 mm, 0.000000000 mm, 0.000000000 mm]
  T2: [0.000000000 mm, 612.500000000 mm, 0.000000000 mm]
  T3: [-612.500000000 mm, 0.000000000 mm, 0.000000000 mm]
  T4: [0.000000000 mm, -612.500000000 mm, 0.000000000 mm]
base_targets:
  B1: [393.250000000 mm, 681.128980076 mm, 0.000000000 mm]
  B2: [-786.500000000 mm, 0.000000000 mm, 0.000000000 mm]
  B3: [393.250000000 mm, -681.128980076 mm, 0.000000000 mm]
