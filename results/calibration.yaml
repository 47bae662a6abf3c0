parameters:
  fixed_equipment_mass:
    value: 0.0
    unit: kg
    standard_error: 94.56271528752838
  arm_mass_per_rotor:
    value: 18.195026263433242
    unit: kg
    standard_error: 14.860082167209624
correlation:
- - 1.0
  - -0.9493489506210051
- - -0.9493489506210051
  - 1.0000000000000002
vehicles:
- name: DJI FlyCart 30, 30 kg over 16 km, minimum gross mass
  file: vehicle_dji_flycart30.yaml
  fitted: false
  published:
    range:
      value: 16.0
      unit: km
  before:
    gross_mass:
      value: 47.92189587370013
      unit: kg
  after:
    gross_mass:
      value: 285.07739278269065
      unit: kg
  leave_one_out:
    gross_mass:
      value: null
      unit: kg
- name: EHang 216, 220 kg over 35 km, minimum gross mass
  file: vehicle_ehang216.yaml
  fitted: false
  published:
    range:
      value: 35.0
      unit: km
  before:
    gross_mass:
      value: 421.797024351871
      unit: kg
  after:
    gross_mass:
      value: 585.8818090978268
      unit: kg
  leave_one_out:
    gross_mass:
      value: null
      unit: kg
- name: GRIFF 300, 225 kg payload, maximum hover endurance
  file: vehicle_griff300.yaml
  fitted: false
  published:
    gross_mass:
      value: 300.0
      unit: kg
    empty_mass:
      value: 75.0
      unit: kg
    hover_endurance:
      value: 45.0
      unit: min
  before:
    empty_mass:
      value: null
      unit: kg
  after:
    empty_mass:
      value: null
      unit: kg
  leave_one_out:
    empty_mass:
      value: null
      unit: kg
- name: Malloy T-650, 300 kg over 30 km, minimum gross mass
  file: vehicle_malloy_t650.yaml
  fitted: false
  published:
    range:
      value: 30.0
      unit: km
  before:
    gross_mass:
      value: 566.4491004235699
      unit: kg
  after:
    gross_mass:
      value: 708.9933364742545
      unit: kg
  leave_one_out:
    gross_mass:
      value: null
      unit: kg
- name: SKYF, 250 kg over 350 km, minimum gross mass
  file: vehicle_skyf.yaml
  fitted: true
  published:
    empty_mass:
      value: 250.0
      unit: kg
    range:
      value: 350.0
      unit: km
    engine_max_power:
      value: 164.054
      unit: kW
  before:
    empty_mass:
      value: 160.42104143211023
      unit: kg
  after:
    empty_mass:
      value: 287.38556640214324
      unit: kg
  leave_one_out:
    empty_mass:
      value: 302.0629446746783
      unit: kg
- name: SureFly, 400 lb over 70 mi, minimum gross mass
  file: vehicle_surefly.yaml
  fitted: true
  published:
    gross_mass:
      value: 680.388555
      unit: kg
    range:
      value: 112.65408000000001
      unit: km
    engine_max_power:
      value: 149.14
      unit: kW
  before:
    gross_mass:
      value: 305.8300988472053
      unit: kg
  after:
    gross_mass:
      value: 449.29395781145024
      unit: kg
  leave_one_out:
    gross_mass:
      value: 434.8088929430253
      unit: kg
- name: Volocopter VoloCity, 200 kg over 35 km, minimum gross mass
  file: vehicle_volocity.yaml
  fitted: true
  published:
    gross_mass:
      value: 900.0
      unit: kg
    empty_mass:
      value: 700.0
      unit: kg
    range:
      value: 35.0
      unit: km
  before:
    gross_mass:
      value: 383.9321964987729
      unit: kg
  after:
    gross_mass:
      value: 545.112112120288
      unit: kg
  leave_one_out:
    gross_mass:
      value: 522.8745719201012
      unit: kg
- name: Volocopter 2X, 160 kg over 27 km, minimum gross mass
  file: vehicle_volocopter_2x.yaml
  fitted: true
  published:
    gross_mass:
      value: 450.0
      unit: kg
    range:
      value: 27.0
      unit: km
  before:
    gross_mass:
      value: 281.7468976744931
      unit: kg
  after:
    gross_mass:
      value: 422.8445873706744
      unit: kg
  leave_one_out:
    gross_mass:
      value: 437.3580920705111
      unit: kg
- name: VoloDrone, 200 kg over 40 km, minimum gross mass
  file: vehicle_volodrone.yaml
  fitted: true
  published:
    gross_mass:
      value: 600.0
      unit: kg
    range:
      value: 40.0
      unit: km
  before:
    gross_mass:
      value: 407.3714808982185
      unit: kg
  after:
    gross_mass:
      value: 579.9007395225093
      unit: kg
  leave_one_out:
    gross_mass:
      value: 593.7439037674073
      unit: kg
summary:
  median_error: 0.14954226560857298
  worst_error: 0.3943198754219023
  leave_one_out_median_error: 0.20825177869871325
  leave_one_out_worst_error: 0.4190282534221098
  before_median_error: 0.3738957829455709
  before_worst_error: 0.573408670556919
fit:
  iterations: 3
  converged: true
  residuals:
  - 0.13936383323242504
  - -0.18721059404934842
  - -0.3028069241632787
  - 0.17606982660081255
  - 0.16335740789319078
provenance:
  hybridopt: 0.1.0
  git_commit: 655e299b91a73e675b5ba3a5e790ab9dad4abb2e+dirty
  date_utc: '2026-12-23T19:10:00+00:00'
  python: 3.11.7
  casadi: 3.8.2
  ipopt: 3.14.19
