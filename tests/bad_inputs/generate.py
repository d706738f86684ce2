#!/usr/bin/env python3
# Writes the bad scenario inputs in this folder, their CSV files and README.md
# (the table test_bad_inputs.cpp checks).  The expected line of each error is
# found from a marker in the generated text, independently of the loader.
# Usage: python3 tests/bad_inputs/generate.py tests/bad_inputs
import os, sys
out = sys.argv[1]
os.makedirs(out, exist_ok=True)
os.makedirs(out + "/csv", exist_ok=True)

BASE = """name: bad
duration: 10 s
orbit:
  altitude: 400 km
  eccentricity: 0
terms:
  coriolis: true
output:
  rate: 100 Hz
station:
  mode: prescribed
  mass: 4.0e5 kg
  inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^2}
racks:
  - name: rack
    mass: 54.916 slug
    inertia:
      value:
        - [183, -0.0076831, 0.11565]
        - [-0.0076831, 194.99, -7.1478]
        - [0.11565, -7.1478, 81.279]
      unit: slug*ft^2
    position: [0 m, 3 m, 1.5 m]
umbilicals:
  - name: umbilical
    rack: rack
    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]
    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]
    point: [-0.363 ft, -0.342 ft, -2.42 ft]
    damping_ratio: 0.015
points:
  - name: experiment
    position: [1.75 ft, 1.59 ft, 3.17 ft]
"""

rows = []  # (file, errfile, line, key, reason, breaks)

def line_of(text, marker):
    for i, l in enumerate(text.split("\n")):
        if i > 0 and marker in l:
            return i + 1
    raise SystemExit("marker not found: " + marker)

def case(name, breaks, text, key, reason, marker=None, line=None, errfile=None):
    header = "# bad input: " + breaks + "\n"
    text = header + text
    with open(os.path.join(out, name), "w") as f:
        f.write(text)
    if line is None:
        line = line_of(text, marker) if marker else 0
    rows.append((name, errfile or name, line, key, reason, breaks))

def sub(old, new, base=BASE):
    assert old in base, old
    return base.replace(old, new, 1)

def add(extra, base=BASE):
    return base + extra

# --- syntax and structure
case("empty.yaml", "empty file (only the header comment)", "", "", "empty")
case("truncated.yaml", "truncated YAML: file ends inside a flow list", BASE[: BASE.index("    position:")] + "    position: [0 m, 3 m,\n",
     "", "invalid YAML", line=25)
case("tab_indent.yaml", "tab used for indentation", sub("  mass: 4.0e5 kg", "\tmass: 4.0e5 kg"), "", "invalid YAML", marker="\tmass")
case("bad_indentation.yaml", "key indented deeper than its siblings", sub("  mass: 4.0e5 kg", "      mass: 4.0e5 kg"), "", "invalid YAML", marker="      mass: 4.0e5")
case("two_documents.yaml", "two YAML documents", BASE + "---\nname: other\n", "", "more than one YAML document", marker="name: other")
case("leading_comma.yaml", "a stray ',' before the first key (yaml-cpp 0.7's LoadAll looped forever on it; found by fuzz/fuzz_scenario)", ",\n" + BASE, "", "no document can be read here", line=2)
case("top_level_list.yaml", "top level is a list, not a mapping", "- name: bad\n- duration: 1\n", "", "top level must be a mapping", marker="- name: bad")
case("unknown_top_key.yaml", "unknown top-level key 'umbilical' (typo of umbilicals)", sub("umbilicals:", "umbilical:"), "umbilical", "did you mean 'umbilicals'?", marker="umbilical:")
case("unknown_rack_key.yaml", "unknown rack key 'mas'", sub("    mass: 54.916 slug", "    mas: 54.916 slug"), "racks[0].mas", "unknown key 'mas'; did you mean 'mass'?", marker="mas: 54.916")
case("unknown_orbit_key.yaml", "unknown orbit key 'altitud'", sub("  altitude: 400 km", "  altitud: 400 km"), "orbit.altitud", "did you mean 'altitude'?", marker="altitud:")
case("unknown_term.yaml", "unknown term switch", sub("  coriolis: true", "  coriolis_force: true"), "terms.coriolis_force", "did you mean 'coriolis'?", marker="coriolis_force")
case("duplicate_top_key.yaml", "duplicate top-level key 'duration'", add("duration: 20 s\n"), "duration", "duplicate key 'duration' (first given at line 3)", marker="duration: 20 s")
case("duplicate_rack_key.yaml", "duplicate rack key 'mass'", sub("    position: [0 m, 3 m, 1.5 m]", "    position: [0 m, 3 m, 1.5 m]\n    mass: 30 slug"), "racks[0].mass", "duplicate key 'mass'", marker="mass: 30 slug")
case("missing_orbit.yaml", "no orbit section", BASE.replace("orbit:\n  altitude: 400 km\n  eccentricity: 0\n", ""), "orbit", "missing required key 'orbit'", marker="name: bad")
case("missing_altitude.yaml", "orbit without altitude or semi_major_axis", sub("  altitude: 400 km\n", ""), "orbit.altitude", "semi_major_axis", marker="orbit:")
case("missing_rack_mass.yaml", "rack without mass", sub("    mass: 54.916 slug\n", ""), "racks[0].mass", "missing required key 'mass'", marker="- name: rack")
case("missing_rack_inertia.yaml", "rack without inertia", BASE[: BASE.index("    inertia:\n      value")] + "    position: [0 m, 3 m, 1.5 m]\n" + BASE[BASE.index("umbilicals:"):], "racks[0].inertia", "missing required key 'inertia'", marker="- name: rack")
case("missing_racks.yaml", "no racks section", "name: bad\norbit:\n  altitude: 400 km\n", "racks", "missing required key 'racks'", marker="name: bad")
case("empty_racks.yaml", "racks: [] (no rack)", "name: bad\norbit:\n  altitude: 400 km\nracks: []\n", "racks", "at least one rack", marker="racks: []")
case("null_value.yaml", "key with no value", sub("    mass: 54.916 slug", "    mass:"), "racks[0].mass", "has no value", marker="    mass:")
# --- types
case("mass_is_list.yaml", "scalar given as a list", sub("    mass: 54.916 slug", "    mass: [54.916 slug]"), "racks[0].mass", "expected a number, got a list", marker="mass: [54.916")
case("racks_is_mapping.yaml", "racks given as a mapping", "name: bad\norbit:\n  altitude: 400 km\nracks:\n  name: rack\n  mass: 1 kg\n", "racks", "expected a list", marker="racks:")
case("bool_not_bool.yaml", "term switch that is not a boolean", sub("  coriolis: true", "  coriolis: sometimes"), "terms.coriolis", "expected true or false", marker="coriolis: sometimes")
case("bad_choice_mode.yaml", "station.mode not prescribed|free", sub("  mode: prescribed", "  mode: floating"), "station.mode", "not one of: prescribed, free", marker="mode: floating")
case("vector_two_components.yaml", "position with two components", sub("    position: [0 m, 3 m, 1.5 m]", "    position: [0 m, 3 m]"), "racks[0].position", "expected 3 components", marker="position: [0 m, 3 m]")
case("chunk_not_integer.yaml", "output.chunk not an integer", sub("  rate: 100 Hz", "  rate: 100 Hz\n  chunk: lots"), "output.chunk", "expected an integer", marker="chunk: lots")
# --- units
case("mass_as_force.yaml", "mass given in lbf", sub("    mass: 54.916 slug", "    mass: 54.916 lbf"), "racks[0].mass", "dimension force, expected mass", marker="mass: 54.916 lbf")
case("unknown_unit.yaml", "unknown unit 'slugg'", sub("    mass: 54.916 slug", "    mass: 54.916 slugg"), "racks[0].mass", "unknown unit 'slugg'", marker="slugg")
case("ambiguous_mg.yaml", "'mg' (milligram or milli-g?)", add("disturbances:\n  station:\n    sines:\n      - amplitude: 1 mg\n        frequency: 1 Hz\n"), "disturbances.station.sines[0].amplitude", "milli_g", marker="amplitude: 1 mg")
case("hz_as_angular_rate.yaml", "Hz used for an angular velocity", sub("    position: [0 m, 3 m, 1.5 m]", "    position: [0 m, 3 m, 1.5 m]\n    initial_angular_velocity: [1 Hz, 0, 0]"), "racks[0].initial_angular_velocity[0]", "Hz counts cycles", marker="initial_angular_velocity")
case("stiffness_wrong_unit.yaml", "k_translation in lbf*ft/rad", sub("k_translation: [86.4 lbf/ft,", "k_translation: [86.4 lbf*ft/rad,"), "umbilicals[0].k_translation[0]", "expected stiffness", marker="k_translation")
case("bad_unit_system.yaml", "6x6 units 'imperial'", sub("    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]\n    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]\n",
     "    stiffness:\n      units: imperial\n      value:\n" + "".join("        - [" + ", ".join("1" if i == j else "0" for j in range(6)) + "]\n" for i in range(6))), "umbilicals[0].stiffness.units", "unknown unit system 'imperial'", marker="units: imperial")
case("unit_inside_unit_block.yaml", "element with its own unit inside {value, unit}", sub("        - [183, -0.0076831, 0.11565]", "        - [183 slug*ft^2, -0.0076831, 0.11565]"), "racks[0].inertia.value[0][0]", "plain numbers", marker="[183 slug")
# --- physical checks
case("zero_mass.yaml", "rack mass 0", sub("    mass: 54.916 slug", "    mass: 0 slug"), "racks[0].mass", "must be positive", marker="mass: 0 slug")
case("negative_station_mass.yaml", "station mass negative", sub("  mass: 4.0e5 kg", "  mass: -4.0e5 kg"), "station.mass", "must be positive", marker="mass: -4.0e5")
case("inertia_asymmetric.yaml", "rack inertia not symmetric", sub("        - [-0.0076831, 194.99, -7.1478]", "        - [-0.0076831, 194.99, 7.1478]"), "racks[0].inertia", "not symmetric", marker="    inertia:")
case("inertia_not_pd.yaml", "rack inertia with a negative moment", sub("        - [0.11565, -7.1478, 81.279]", "        - [0.11565, -7.1478, -81.279]"), "racks[0].inertia", "not positive definite", marker="    inertia:")
case("inertia_triangle.yaml", "principal moment larger than the sum of the other two", sub("  inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^2}", "  inertia: {diagonal: [1.02e8, 0.91e8, 2.5e8], unit: kg*m^2}"), "station.inertia", "triangle inequality", marker="2.5e8")
case("stiffness_asymmetric.yaml", "6x6 stiffness not symmetric", sub("    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]\n    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]\n",
     "    stiffness:\n      units: thesis\n      value:\n        - [86.4, 0, 0, 0, 5, 0]\n        - [0, 104.4, 0, 0, 0, 0]\n        - [0, 0, 104.4, 0, 0, 0]\n        - [0, 0, 0, 53.17, 0, 0]\n        - [0, 0, 0, 0, 109.27, 0]\n        - [0, 0, 0, 0, 0, 78.56]\n"), "umbilicals[0].stiffness", "not symmetric", marker="    stiffness:")
case("stiffness_not_psd.yaml", "6x6 stiffness with a negative eigenvalue", sub("    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]\n    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]\n",
     "    stiffness:\n      units: si\n      value:\n        - [1000, 0, 0, 0, 0, 0]\n        - [0, 1000, 0, 0, 0, 0]\n        - [0, 0, -1000, 0, 0, 0]\n        - [0, 0, 0, 100, 0, 0]\n        - [0, 0, 0, 0, 100, 0]\n        - [0, 0, 0, 0, 0, 100]\n"), "umbilicals[0].stiffness", "not positive semi-definite", marker="    stiffness:")
case("stiffness_5x5.yaml", "stiffness given as 5x5", sub("    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]\n    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]\n",
     "    stiffness:\n" + "".join("      - [" + ", ".join("1" if i == j else "0" for j in range(5)) + "]\n" for i in range(5))), "umbilicals[0].stiffness", "6x6 matrix", marker="    stiffness:")
case("negative_k_rotation.yaml", "negative diagonal rotational stiffness", sub("k_rotation: [53.17 lbf*ft/rad,", "k_rotation: [-53.17 lbf*ft/rad,"), "umbilicals[0].k_rotation", "must not be negative", marker="k_rotation")
case("stiffness_both_forms.yaml", "both stiffness and k_translation/k_rotation", sub("    point: [-0.363 ft", "    stiffness: {value: [[1,0,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]}\n    point: [-0.363 ft"), "umbilicals[0].stiffness", "not both", marker="    stiffness:")
case("damping_both_forms.yaml", "both damping matrix and damping_ratio", sub("    damping_ratio: 0.015", "    damping_ratio: 0.015\n    damping: [[1,0,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]"), "umbilicals[0].damping_ratio", "not both", marker="damping_ratio")
case("amplitude_factor_below_one.yaml", "amplitude-dependent umbilical softer for small motions", sub("    damping_ratio: 0.015", "    damping_ratio: 0.015\n    amplitude_dependence: {small_motion_factor: 0.5, transition: 1 mm}"), "umbilicals[0].amplitude_dependence.small_motion_factor", "must be >= 1", marker="amplitude_dependence")
case("amplitude_transition_missing.yaml", "amplitude-dependent umbilical without its transition", sub("    damping_ratio: 0.015", "    damping_ratio: 0.015\n    amplitude_dependence:\n      small_motion_factor: 2"), "umbilicals[0].amplitude_dependence.transition", "missing", marker="amplitude_dependence")
case("amplitude_transition_time.yaml", "amplitude transition given as a time", sub("    damping_ratio: 0.015", "    damping_ratio: 0.015\n    amplitude_dependence:\n      small_motion_factor: 2\n      transition: 1 s"), "umbilicals[0].amplitude_dependence.transition", "length", marker="transition: 1 s")
case("negative_damping_ratio.yaml", "damping_ratio < 0", sub("    damping_ratio: 0.015", "    damping_ratio: -0.015"), "umbilicals[0].damping_ratio", "must not be negative", marker="damping_ratio")
case("perigee_inside_earth.yaml", "semi-major axis below the Earth's radius", sub("  altitude: 400 km", "  semi_major_axis: 6000 km"), "orbit.semi_major_axis", "inside the Earth", marker="semi_major_axis")
case("perigee_eccentric.yaml", "eccentric orbit whose perigee is inside the Earth", sub("  eccentricity: 0", "  eccentricity: 0.1"), "orbit.altitude", "inside the Earth", marker="altitude: 400 km")
case("eccentricity_one.yaml", "eccentricity 1 (not a closed orbit)", sub("  eccentricity: 0", "  eccentricity: 1"), "orbit.eccentricity", "[0, 1)", marker="eccentricity: 1")
case("altitude_and_sma.yaml", "both altitude and semi_major_axis", sub("  eccentricity: 0", "  eccentricity: 0\n  semi_major_axis: 6778 km"), "orbit.semi_major_axis", "not both", marker="semi_major_axis")
case("zero_duration.yaml", "duration 0", sub("duration: 10 s", "duration: 0 s"), "duration", "must be positive", marker="duration: 0 s")
case("negative_duration.yaml", "duration < 0", sub("duration: 10 s", "duration: -10 s"), "duration", "must be positive", marker="duration: -10 s")
case("zero_output_rate.yaml", "output.rate 0", sub("  rate: 100 Hz", "  rate: 0 Hz"), "output.rate", "must be positive", marker="rate: 0 Hz")
case("negative_output_rate.yaml", "output.rate < 0", sub("  rate: 100 Hz", "  rate: -1 Hz"), "output.rate", "must be positive", marker="rate: -1 Hz")
case("checkpoint_interval_length.yaml", "checkpoint interval given as a length", sub("  rate: 100 Hz", "  rate: 100 Hz\n  checkpoint_interval: 5 m"), "output.checkpoint_interval", "dimension length, expected time", marker="checkpoint_interval: 5 m")
case("checkpoint_interval_zero.yaml", "checkpoint interval 0", sub("  rate: 100 Hz", "  rate: 100 Hz\n  checkpoint_interval: 0 s"), "output.checkpoint_interval", "must be positive", marker="checkpoint_interval: 0 s")
case("nan_value.yaml", "YAML .nan as a mass", sub("    mass: 54.916 slug", "    mass: .nan"), "racks[0].mass", "not a finite number", marker="mass: .nan")
case("nan_text.yaml", "'nan kg' as a mass", sub("    mass: 54.916 slug", "    mass: nan kg"), "racks[0].mass", "not a finite number", marker="mass: nan")
case("inf_value.yaml", "infinite component in a vector", sub("    position: [0 m, 3 m, 1.5 m]", "    position: [0 m, .inf, 1.5 m]"), "racks[0].position[1]", "not a finite number", marker="position: [0 m, .inf")
case("bare_mass.yaml", "rack mass given as a bare number (no unit)", sub("    mass: 54.916 slug", "    mass: 30"), "racks[0].mass", "needs a unit of mass, e.g. '30 kg' or '2.05565 slug'", marker="mass: 30")
case("bare_speed.yaml", "disturber speed given as a bare number (no unit)", add("disturbers:\n  - name: fan\n    rotor_mass: 2 kg\n    rotor_radius: 0.1 m\n    speed: 30\n"), "disturbers[0].speed", "needs a unit of angular rate or frequency, e.g. '30 Hz' or '1800 rpm'", marker="speed: 30")
case("bare_vector_component.yaml", "one component of a position without a unit", sub("    position: [0 m, 3 m, 1.5 m]", "    position: [0 m, 3, 1.5 m]"), "racks[0].position[1]", "needs a unit of length, e.g. '3 m'", marker="position: [0 m, 3, 1.5 m]")
case("bare_matrix6.yaml", "6x6 stiffness as bare numbers without units: si|thesis", sub("    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]\n    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]\n", "    stiffness:\n" + "".join("      - [" + ", ".join("100" if i == j else "0" for j in range(6)) + "]\n" for i in range(6))), "umbilicals[0].stiffness[0][0]", "units: si", marker="      - [100, 0")
case("bare_numbers_imperial.yaml", "bare_numbers with a value other than si", "bare_numbers: imperial\n" + BASE, "bare_numbers", "not one of: none, si", marker="bare_numbers: imperial")
case("unit_spelling_lbs_mass.yaml", "'lbs' as a mass: the suggestion is the pound-mass", sub("    mass: 54.916 slug", "    mass: 1771 lbs"), "racks[0].mass", "did you mean 'lbm'?", marker="mass: 1771 lbs")
case("unit_spelling_metre.yaml", "'metre' as a length", sub("    position: [0 m, 3 m, 1.5 m]", "    position: [0 m, 3 metre, 1.5 m]"), "racks[0].position[1]", "did you mean 'm'?", marker="3 metre")
case("huge_value.yaml", "|value| > 1e30", sub("  mass: 4.0e5 kg", "  mass: 1e31 kg"), "station.mass", "too large", marker="mass: 1e31")
case("overflow_value.yaml", "number that overflows a double", sub("duration: 10 s", "duration: 1e999 s"), "duration", "not a finite number", marker="duration: 1e999")
# --- cross references
case("umbilical_unknown_rack.yaml", "umbilical names a rack that does not exist", sub("    rack: rack", "    rack: rack2"), "umbilicals[0].rack", "no rack named 'rack2'", marker="rack: rack2")
case("disturber_unknown_body.yaml", "disturber on a non-existent body", add("disturbers:\n  - name: fan\n    body: shelf\n    rotor_mass: 2 kg\n    rotor_radius: 0.1 m\n    speed: 10 Hz\n"), "disturbers[0].body", "no body named 'shelf'", marker="body: shelf")
case("point_unknown_body.yaml", "science point on a non-existent body", sub("  - name: experiment", "  - name: experiment\n    body: rak"), "points[0].body", "no body named 'rak'", marker="body: rak")
case("duplicate_rack_name.yaml", "two racks with the same name", sub("umbilicals:", "  - name: rack\n    mass: 1 kg\n    inertia: {diagonal: [1, 1, 1], unit: kg*m^2}\numbilicals:"), "racks[1].name", "duplicate rack name 'rack'", marker="  - name: rack\n" and None, line=25)
case("rack_named_station.yaml", "rack named 'station' (reserved)", sub("  - name: rack", "  - name: station"), "racks[0].name", "reserved", marker="name: station")
# --- disturbers and disturbances
case("zero_axis.yaml", "disturber axis [0, 0, 0]", add("disturbers:\n  - name: fan\n    axis: [0, 0, 0]\n    rotor_mass: 2 kg\n    rotor_radius: 0.1 m\n    speed: 10 Hz\n"), "disturbers[0].axis", "must not be zero", marker="axis: [0, 0, 0]")
case("disturber_missing_speed.yaml", "disturber without speed", add("disturbers:\n  - name: fan\n    rotor_mass: 2 kg\n    rotor_radius: 0.1 m\n"), "disturbers[0].speed", "missing required key 'speed'", marker="  - name: fan")
case("disturber_no_imbalance.yaml", "neither imbalance_mass nor rotor_mass", add("disturbers:\n  - name: fan\n    eccentricity: 1 mm\n    speed: 10 Hz\n"), "disturbers[0].imbalance_mass", "Appendix C", marker="  - name: fan")
case("disturber_speed_as_length.yaml", "speed in m/s", add("disturbers:\n  - name: fan\n    rotor_mass: 2 kg\n    rotor_radius: 0.1 m\n    speed: 10 m/s\n"), "disturbers[0].speed", "angular speed", marker="speed: 10 m/s")
case("psd_negative.yaml", "negative PSD value", add("disturbances:\n  station:\n    random:\n      - psd_frequency: [0.01 Hz, 1 Hz, 10 Hz]\n        psd_value: {value: [1e-12, -1e-12, 1e-12], unit: (m/s^2)^2/Hz}\n"), "disturbances.station.random[0].psd_value", "negative", marker="psd_value")
case("psd_non_increasing.yaml", "PSD frequencies not increasing", add("disturbances:\n  station:\n    random:\n      - psd_frequency: [0.01 Hz, 1 Hz, 0.5 Hz]\n        psd_value: {value: [1e-12, 1e-12, 1e-12], unit: (m/s^2)^2/Hz}\n"), "disturbances.station.random[0].psd_frequency", "increase strictly", marker="psd_frequency")
case("psd_length_mismatch.yaml", "PSD values and frequencies of different lengths", add("disturbances:\n  station:\n    random:\n      - psd_frequency: [0.01 Hz, 1 Hz]\n        psd_value: {value: [1e-12], unit: (m/s^2)^2/Hz}\n"), "disturbances.station.random[0].psd_value", "1 values for 2 frequencies", marker="psd_value")
case("sine_zero_axis.yaml", "station sine along a zero axis", add("disturbances:\n  station:\n    sines:\n      - axis: [0, 0, 0]\n        amplitude: 0.1 ug\n        frequency: 0.1 Hz\n"), "disturbances.station.sines[0].axis", "must not be zero", marker="axis: [0, 0, 0]")
case("sine_frequency_rad_s.yaml", "sine frequency in rad/s", add("disturbances:\n  station:\n    sines:\n      - amplitude: 0.1 ug\n        frequency: 0.6 rad/s\n"), "disturbances.station.sines[0].frequency", "not rad/s", marker="frequency: 0.6 rad/s")
# --- CSV
CSV_YAML = "disturbances:\n  station:\n    csv:\n      file: csv/{f}\n      columns: [ax, ay, az]\n      unit: ug\n"
with open(out + "/csv/empty.csv", "w") as f: f.write("")
with open(out + "/csv/non_monotonic.csv", "w") as f: f.write("time,ax,ay,az\n0.0,0.1,0,0\n0.1,0.2,0,0\n0.1,0.3,0,0\n")
with open(out + "/csv/nan.csv", "w") as f: f.write("time,ax,ay,az\n0.0,0.1,0,0\n0.1,nan,0,0\n0.2,0.3,0,0\n")
with open(out + "/csv/wrong_column.csv", "w") as f: f.write("time,x,y,z\n0.0,0.1,0,0\n0.1,0.2,0,0\n")
with open(out + "/csv/short_row.csv", "w") as f: f.write("time,ax,ay,az\n0.0,0.1,0,0\n0.1,0.2,0\n")
with open(out + "/csv/one_sample.csv", "w") as f: f.write("time,ax,ay,az\n0.0,0.1,0,0\n")
case("csv_missing.yaml", "CSV file that does not exist", add(CSV_YAML.format(f="missing.csv")), "disturbances.station.csv.file", "cannot open CSV file", marker="file: csv/missing.csv")
case("csv_empty.yaml", "empty CSV file", add(CSV_YAML.format(f="empty.csv")), "disturbances.station.csv.file", "is empty", line=0, errfile="csv/empty.csv")
case("csv_non_monotonic.yaml", "CSV time not strictly increasing (line 4)", add(CSV_YAML.format(f="non_monotonic.csv")), "disturbances.station.csv.file", "increase strictly", line=4, errfile="csv/non_monotonic.csv")
case("csv_nan.yaml", "CSV with a NaN sample (line 3)", add(CSV_YAML.format(f="nan.csv")), "disturbances.station.csv.file", "not finite", line=3, errfile="csv/nan.csv")
case("csv_wrong_column.yaml", "CSV header lacks column 'ax'", add(CSV_YAML.format(f="wrong_column.csv")), "disturbances.station.csv.file", "no column 'ax'", line=1, errfile="csv/wrong_column.csv")
case("csv_short_row.yaml", "CSV row with too few fields (line 3)", add(CSV_YAML.format(f="short_row.csv")), "disturbances.station.csv.file", "3 fields", line=3, errfile="csv/short_row.csv")
case("csv_one_sample.yaml", "CSV with a single sample", add(CSV_YAML.format(f="one_sample.csv")), "disturbances.station.csv.file", "at least two samples", line=2, errfile="csv/one_sample.csv")
case("csv_wrong_unit.yaml", "CSV unit that is not an acceleration", add(CSV_YAML.format(f="nan.csv").replace("unit: ug", "unit: ft")), "disturbances.station.csv.unit", "expected acceleration", marker="unit: ft")
case("csv_no_unit.yaml", "CSV input without its unit", add(CSV_YAML.format(f="nan.csv").replace("      unit: ug\n", "")), "disturbances.station.csv.unit", "missing required key 'unit'", marker="    csv:")
case("csv_two_columns.yaml", "csv.columns with two names", add(CSV_YAML.format(f="nan.csv").replace("[ax, ay, az]", "[ax, ay]")), "disturbances.station.csv.columns", "expected 3 column names", marker="columns: [ax, ay]")

# --- ARIS (aris: section)
ARIS = "aris:\n  enabled: true\n  rack: rack\n"
case("aris_improper_tf.yaml", "ARIS block with deg(num) > deg(den)", add(ARIS + "  controller:\n    lag: {num: [1, 0, 0], den: [1, 1]}\n"), "aris.controller.lag", "improper", marker="lag: {num")
case("aris_singular_geometry.yaml", "three actuators failed: Tutox has rank < 6", add(ARIS + "  failed_actuators: [1, 2, 3]\n"), "aris.failed_actuators", "singular actuator geometry", marker="failed_actuators")
case("aris_unknown_block.yaml", "unknown controller block 'elliptc'", add(ARIS + "  controller:\n    elliptc: {num: [1], den: [1, 1]}\n"), "aris.controller.elliptc", "did you mean 'elliptic'?", marker="elliptc")
case("aris_zpk_without_gain.yaml", "zeros/poles block without its gain", add(ARIS + "  controller:\n    accel_comp:\n      zeros: [-0.1 rad/s]\n      poles: [-0.04 rad/s, -0.5 rad/s]\n"), "aris.controller.accel_comp.gain", "missing required key 'gain'", marker="accel_comp:")
case("aris_two_block_forms.yaml", "block given both as num/den and as zeros/poles", add(ARIS + "  controller:\n    pos_filter: {num: [1], den: [1, 1], poles: [-1 rad/s], gain: 1}\n"), "aris.controller.pos_filter", "give one of", marker="pos_filter:")
case("aris_elliptic_stopband.yaml", "elliptic stopband attenuation below its ripple", add(ARIS + "  controller:\n    elliptic:\n      elliptic: {order: 8, passband: 25 Hz, ripple: 3 dB, stopband: 2 dB}\n"), "aris.controller.elliptic.elliptic.stopband", "must exceed the passband ripple", marker="      elliptic: {order")
case("aris_force_limit_count.yaml", "force_limit list of 2 (needs 1 or 8)", add(ARIS + "  force_limit: [1 N, 2 N]\n"), "aris.force_limit", "list of 8", marker="force_limit")
case("aris_bad_location.yaml", "accelerometer location neither heads nor cm", add(ARIS + "  sensors:\n    accelerometers: {location: head}\n"), "aris.sensors.accelerometers.location", "not one of: heads, cm", marker="accelerometers:")
RACK_ARIS = "    position: [0 m, 3 m, 1.5 m]\n    aris:\n      enabled: true\n"
case("aris_both_forms.yaml", "one rack's ARIS given twice: in racks[0].aris and in the top-level aris: naming the same rack", sub("    position: [0 m, 3 m, 1.5 m]\n", RACK_ARIS, add(ARIS)), "racks[0].aris", "has an ARIS already, from the top-level aris: (line 37)", marker="    aris:")
case("aris_rack_key_in_rack.yaml", "racks[0].aris with a rack: key (it isolates its own rack)", sub("    position: [0 m, 3 m, 1.5 m]\n", RACK_ARIS + "      rack: rack\n"), "racks[0].aris.rack", "leave 'rack' out", marker="      rack: rack")
case("aris_rack_unknown_key.yaml", "unknown key 'loop_gian' in racks[0].aris", sub("    position: [0 m, 3 m, 1.5 m]\n", RACK_ARIS + "      loop_gian: 2\n"), "racks[0].aris.loop_gian", "did you mean 'loop_gain'?", marker="loop_gian")

# --- magnitudes no physical input has
case("denormal_mass.yaml", "rack mass 4.9e-324 kg (denormal: Simbody would see a NaN inertia)", sub("    mass: 54.916 slug", "    mass: 4.9e-324 kg"), "racks[0].mass", "is denormal", marker="mass: 4.9e-324 kg")
case("absurd_mass.yaml", "rack mass 1e40 kg (beyond 1e30 in SI)", sub("    mass: 54.916 slug", "    mass: 1e40 kg"), "racks[0].mass", "too large", marker="mass: 1e40 kg")
case("denormal_stiffness.yaml", "umbilical stiffness 1e-320 N/m (denormal)", sub("k_translation: [86.4 lbf/ft,", "k_translation: [1e-320 N/m,"), "umbilicals[0].k_translation[0]", "is denormal", marker="k_translation: [1e-320 N/m")

# --- the flexible station (station.mode: flexible)
FLEX = """  mode: flexible
  nodes:
    - {name: site_a, position: [0 m, 3 m, 1.5 m]}
    - {name: pump, position: [20 m, -5 m, 2 m]}
  modes:
    - frequency: 0.8 Hz
      damping_ratio: 0.01
      modal_mass: 1.0e4 kg
      shape:
        site_a: {translation: [0.0, 0.0, 1.0], rotation: [0 rad/m, 0.01 rad/m, 0 rad/m]}
"""
def flex(text=FLEX, base=BASE):
    return sub("  mode: prescribed\n", text, base)
case("flex_unknown_shape_node.yaml", "a mode shape at a node that station.nodes does not list", flex(FLEX.replace("        site_a: {", "        site_b: {")), "station.modes[0].shape.site_b", "did you mean 'site_a'?", marker="site_b: {")
case("flex_duplicate_node.yaml", "two station nodes with one name", flex(FLEX.replace("name: pump", "name: site_a")), "station.nodes[1].name", "duplicate station node name 'site_a'", marker="name: site_a, position: [20 m")
case("flex_zero_frequency.yaml", "a mode of frequency 0", flex(FLEX.replace("frequency: 0.8 Hz", "frequency: 0 Hz")), "station.modes[0].frequency", "must be positive", marker="frequency: 0 Hz")
case("flex_negative_damping.yaml", "a mode with a negative damping ratio", flex(FLEX.replace("damping_ratio: 0.01", "damping_ratio: -0.01")), "station.modes[0].damping_ratio", "must not be negative", marker="damping_ratio: -0.01")
case("flex_missing_modal_mass.yaml", "a mode without its modal mass", flex(FLEX.replace("      modal_mass: 1.0e4 kg\n", "")), "station.modes[0].modal_mass", "missing required key 'modal_mass'", marker="- frequency: 0.8 Hz")
case("flex_rotation_unit.yaml", "a rotation shape without its unit rad/m", flex(FLEX.replace("rotation: [0 rad/m, 0.01 rad/m, 0 rad/m]", "rotation: [0 rad, 0.01 rad, 0 rad]")), "station.modes[0].shape.site_a.rotation[0]", "expected", marker="rotation: [0 rad,")
case("flex_keys_on_rigid_station.yaml", "station.nodes on a station that is not flexible", sub("  mode: prescribed\n", "  mode: free\n  nodes:\n    - {name: site_a, position: [0 m, 3 m, 1.5 m]}\n"), "station.nodes", "give it with station.mode: flexible", marker="  nodes:")
case("flex_no_modes.yaml", "a flexible station without modes", flex(FLEX[: FLEX.index("  modes:")]), "station.modes", "missing required key 'modes'", marker="station:")
case("flex_node_on_rigid_station.yaml", "racks[0].station_node on a station that is not flexible", sub("    position: [0 m, 3 m, 1.5 m]\n", "    position: [0 m, 3 m, 1.5 m]\n    station_node: site_a\n"), "racks[0].station_node", "the station is not flexible", marker="station_node: site_a")
case("flex_unknown_rack_node.yaml", "racks[0].station_node names no station node", flex(base=sub("    position: [0 m, 3 m, 1.5 m]\n", "    position: [0 m, 3 m, 1.5 m]\n    station_node: site_x\n")), "racks[0].station_node", "no station node named 'site_x'", marker="station_node: site_x")
case("flex_point_node_on_rack.yaml", "a science point on a node but on body rack", flex(base=sub("    position: [1.75 ft, 1.59 ft, 3.17 ft]\n", "    position: [1.75 ft, 1.59 ft, 3.17 ft]\n    node: pump\n")), "points[0].node", "give it with body: station", marker="    node: pump")
case("flex_actuator_nodes_count.yaml", "aris.actuator_nodes with 2 names (needs 8)", flex(base=add("aris:\n  enabled: true\n  rack: rack\n  actuator_nodes: [site_a, pump]\n")), "aris.actuator_nodes", "8 actuators, got 2", marker="actuator_nodes")

with open(out + "/README.md", "w") as f:
    f.write("""# Bad scenario inputs

Each `.yaml` file here breaks one rule of the scenario schema (the first line
of each file says which).  `tests/scenario/test_bad_inputs.cpp` reads the table
below, loads every file, and checks that it throws `arisim::InputError` with
exactly this file (the scenario, or the CSV it names), 1-based line, key path,
and a reason containing the given text.  A line of `0` means the error has no
line (an empty file); a key of `-` means the error is about the document itself
(YAML syntax, empty file) and has no key path.  Every `.yaml` file in this
folder must have a row.  CSV inputs are in `csv/`.  The files and this table
are written by `generate.py` (edit it and rerun rather than editing by hand).

| input | error file | line | key | reason contains | what it breaks |
| --- | --- | --- | --- | --- | --- |
""")
    for (name, ef, line, key, reason, breaks) in rows:
        f.write("| `%s` | `%s` | %d | `%s` | `%s` | %s |\n" % (name, ef, line, key or "-", reason.replace("|", "\\|"), breaks))
print(len(rows), "cases")
