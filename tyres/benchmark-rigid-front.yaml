# Front wheel of the Meijaard et al. 2007 benchmark bicycle: a thin rigid disc
# (MODEL.md §10). Rigid tyres have no force law: the equilibrium imposes
# slip angle 0 and longitudinal slip 0 (MODEL.md §6, §7).
name: Meijaard 2007 benchmark front wheel (rigid thin disc)
source: >-
  J. P. Meijaard, J. M. Papadopoulos, A. Ruina, A. L. Schwab, "Linearized
  dynamics equations for the balance and steer of a bicycle: a benchmark and
  review", Proc. R. Soc. A 463:1955-1982 (2007), Table 1
model: rigid

# Table 1: front wheel radius 0.35 m; a knife-edge wheel has no crown.
geometry:
  outer_radius_m: 0.35
  crown_radius_m: 0
