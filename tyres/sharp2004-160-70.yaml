# 160/70 ZR17 tyre (the tyre of Pacejka's data), motorcycle Magic Formula of
# Sharp, Evangelou & Limebeer 2004 (seed 004, §4), as specified in MODEL.md §7.
name: Sharp 2004 160/70 ZR17
source: >-
  R. S. Sharp, S. Evangelou, D. J. N. Limebeer, "Advances in the modelling of
  motorcycle dynamics", Multibody System Dynamics 12:251-283 (2004), §4,
  Tables I-III, §4.4
model: magic-formula

# Outer radius = rim radius + aspect ratio × section width:
# 17 in × 0.0254 m/in / 2 + 0.70 × 0.160 m = 0.2159 + 0.112 = 0.3279 m.
# Crown radius: §4.3, 0.08 m for the 160/70.
geometry:
  outer_radius_m: 0.3279
  crown_radius_m: 0.08

magic_formula:
  Fz0_N: 1600   # §4.1: nominal load of the 160/70 fit
  R0_m: 0.08    # §4.3: crown radius of the fit, eqs. (19), (22)

  # Table I; eqs. (1)-(6).
  longitudinal:
    Cx: 1.6064
    pDx1: 1.2017
    pDx2: -0.0922
    pEx1: 0.0263
    pEx2: 0.27056
    pEx3: -0.0769
    pEx4: 1.1268
    pKx1: 25.94
    pKx2: -4.233
    pKx3: 0.3369

  # Table II, 160/70 (top row); eqs. (7)-(13).
  lateral:
    Cy: 0.93921
    pDy1: 1.1524
    pDy2: -0.01794
    pDy3: -0.06531
    pEy1: -0.94635
    pEy2: -0.09845
    pEy4: -1.6416
    pKy1: 26.601
    pKy2: 1.0167
    pKy3: 1.4989
    pKy4: 0.52567
    pKy5: -0.24064
    Cgamma: 0.50732
    pKy6: 0.7667
    pKy7: 0
    Egamma: -4.7481

  # Table III, 160/70 (top row); eqs. (14)-(22).
  aligning:
    Ct: 1.3115
    qBz1: 10.354
    qBz2: 4.3004
    qBz5: -0.34033
    qBz6: -0.13202
    qBz9: 10.118
    qBz10: -1.0508
    qDz1: 0.20059
    qDz2: 0.05282
    qDz3: -0.21116
    qDz4: -0.15941
    qDz8: 0.30941
    qDz9: 0
    qDz10: 0.10037
    qDz11: 0
    qEz1: -3.9247
    qEz2: 10.809
    qEz5: 0.9836
    qHz3: -0.04908
    qHz4: 0

  # §4.4 (this tyre at 3 kN); eqs. (23)-(31).
  combined:
    rBx1: 13.476
    rBx2: 11.354
    Cxa: 1.1231
    rBy1: 7.7856
    rBy2: 8.1697
    rBy3: -0.05914
    Cyk: 1.0533

  # MODEL.md §7 user scaling factors; 1 reproduces the published fit.
  scaling:
    LMUX: 1
    LMUY: 1
    LKX: 1
    LKY: 1
    LKYC: 1
    LTR: 1
    LRES: 1
