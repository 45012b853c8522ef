# The benchmark bicycle of Meijaard, Papadopoulos, Ruina & Schwab (2007),
# "Linearized dynamics equations for the balance and steer of a bicycle: a
# benchmark and review", Proc. R. Soc. A 463:1955-1982, Table 1, with rigid
# thin wheels (MODEL.md §10). Every value below is Table 1's; the paper's
# axes are ours (x forward, z down, origin at the rear contact) and its I_xz
# is the inertia-matrix entry, as here.
name: Meijaard 2007 benchmark bicycle
source: Meijaard et al. 2007, Proc. R. Soc. A 463:1955-1982, Table 1
gravity_mps2: 9.81
tyres:
  rear: ../tyres/benchmark-rigid-rear.yaml    # r_R = 0.3 m, thin rigid disc
  front: ../tyres/benchmark-rigid-front.yaml  # r_F = 0.35 m, thin rigid disc
geometry:
  wheelbase_m: 1.02        # w
  caster_deg: 18           # steer axis tilt λ = π/10 rad
  trail_m: 0.08            # c
rear_wheel:
  mass_kg: 2               # m_R
  spin_inertia_kgm2: 0.12        # I_Ryy
  diametral_inertia_kgm2: 0.0603 # I_Rxx
  rolling_resistance: 0    # not in the benchmark
front_wheel:
  mass_kg: 3               # m_F
  spin_inertia_kgm2: 0.28        # I_Fyy
  diametral_inertia_kgm2: 0.1405 # I_Fxx
  rolling_resistance: 0
rear_frame:                # rear body and frame B, rider included
  mass_kg: 85
  x_m: 0.3
  z_m: -0.9
  I_xx_kgm2: 9.2
  I_yy_kgm2: 11
  I_zz_kgm2: 2.8
  I_xz_kgm2: 2.4
front_frame:               # handlebar and fork assembly H
  mass_kg: 4
  x_m: 0.9
  z_m: -0.7
  I_xx_kgm2: 0.05892
  I_yy_kgm2: 0.06
  I_zz_kgm2: 0.00708
  I_xz_kgm2: -0.00756
aerodynamics:              # none in the benchmark
  air_density_kgpm3: 0
  drag_area_m2: 0
  lift_area_m2: 0
  x_m: 0
  z_m: 0
