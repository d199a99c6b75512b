# Hinge-linkage variants against the seed (MODEL.md, "Hinge linkage": near full
# extension the seed's moment arm goes to zero, so the damper can barely brake
# terminal extension). Each variant is a set of scenario keys over the base; the
# gait and the damper (stroke 190 to 235 mm, Imax 2 A) are the built-in scenario's.
#   mrknee geometry examples/geometry/variants.yaml --out runs/geometry-variants
#   mrknee sweep runs/geometry-variants/variants_sweep.yaml   # their tracking metrics
variants:
  # Seed section 2.1: |CB| = 45 mm, |CD| = 240 mm, psi0 = 0.
  - {name: seed, linkage.l_cb_mm: 45, linkage.l_cd_mm: 240, linkage.psi0_deg: 0}
  # A longer knee link: a larger moment arm (about lCB at 90 deg), but the damper
  # gets as short as lCD - lCB = 180 mm, below the seed damper's 190 mm. Kept on
  # the seed's damper on purpose: the table flags that it does not fit.
  - {name: long-knee-link, linkage.l_cb_mm: 60, linkage.l_cd_mm: 240, linkage.psi0_deg: 0}
  # B turned 15 deg forward at full extension: psi = phi + 15 deg keeps the moment
  # arm away from zero at terminal extension (about 14 mm at 0 deg instead of 0).
  # It needs about 38 mm of stroke, from 199 to 237 mm: a 55 mm damper, 195 to
  # 250 mm, mid-stroke reference as the seed's.
  - {name: psi0-15deg, linkage.l_cb_mm: 45, linkage.l_cd_mm: 240, linkage.psi0_deg: 15,
     damper.length_min_mm: 195, damper.length_max_mm: 250, damper.ref_length_mm: 222.5}
  # Free stations (thigh and shank frames, mm from C, y up along the segment):
  # B forward of the thigh axis, D behind the shank axis: angle BCD at full
  # extension is atan(15/42) + atan(20/239) = 24.4 deg, |CB| 44.6 mm, |CD| 239.8 mm.
  # Lengths 203 to 244 mm: the same 55 mm damper as psi0-15deg.
  - {name: free-stations, linkage.b_mm: [15, -42], linkage.d_mm: [-20, -239],
     damper.length_min_mm: 195, damper.length_max_mm: 250, damper.ref_length_mm: 222.5}
  # Built to pass through a toggle inside the gait's range: psi = phi - 30 deg
  # crosses 0 at 30 deg flexion, where the moment arm changes sign.
  - {name: toggle-psi0-minus30, linkage.l_cb_mm: 45, linkage.l_cd_mm: 240, linkage.psi0_deg: -30}
