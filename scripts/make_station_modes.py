#!/usr/bin/python3
"""An illustrative modal set of a space station, for station.mode: flexible.

ILLUSTRATIVE, NOT DATA OF ANY REAL STATION (not ISS data).  The numbers are
chosen to give a station of realistic size and a realistic band of structural
modes (0.1-5 Hz), nothing more.

How it is built:
  * a free-free finite-element frame in station axes (x forward along the
    pressurised modules, y starboard along the truss, z nadir): a truss of 10
    Euler-Bernoulli 3-D beam elements (10 m each) from y = -50 m to +50 m, with a
    solar-array mass and rotary inertia at each end, crossed at its centre by a
    chain of 7 module beam elements (10 m each) from x = -30 m to +40 m;
  * lumped masses and rotary inertias at the finite-element nodes (modules
    ~18 t, truss segments ~14 t, each array 30 t; about 340 t in all);
  * at each of the two rack sites, the rack bay: the secondary structure the
    rack's station-side attachments sit on (its pivots and knee braces, the
    utility panel the umbilical plugs into, the lower ends of the ARIS
    actuators).  Each bay is a 1 m wide, 2 m tall grid of 3 x 3 nodes in the
    rack's back plane (12 aluminium tube beam elements, 40 mm diameter, 2 mm
    wall; 40 kg and 2 kg m^2 lumped at each node: the bay frame and its share of
    the module wall), held off the module's beam node by four standoff tubes
    (80 mm, 3 mm wall) from its corners.  The bay is deliberately soft, so that
    its first local modes (about 2.5 and 2.9 Hz) fall inside the set's band and
    the station's motion differs across a rack's footprint (a real rack bay is
    stiffer; the point is to measure the thesis's local-rigidity assumption, not
    to predict it).  Without the bays every attachment of a rack would sit on
    one beam node and move rigidly with it;
  * the generalised eigenproblem K v = w^2 M v solved by scipy.linalg.eigh,
    which returns M-orthonormal vectors (v^T M v = 1: mass-normalised);
  * the six rigid-body modes (w ~ 0) removed, checked against the exact rigid
    fields; the first 24 elastic modes kept (0.13-3.4 Hz: the 20 global modes
    of the station and the first two local modes of each rack bay);
  * modal damping 0.5 % at the lowest kept mode rising linearly to 2 % at the
    highest;
  * shapes output at sites rigidly attached to finite-element nodes (a site at
    offset r from its node moves with u + theta x r, turns with theta): at each
    rack bay its centre (rack_site_a, rack_site_b: the rack's own node) and its
    umbilical's attachment (umbilical_a, umbilical_b, at the umbilical centroid
    of scenarios/flexible_station.yaml); at rack_a's bay the lower ends of its 8
    ARIS actuators (aris_a_1 .. aris_a_8, at the pushrod ends of the thesis's
    actuator geometry, on the nearest bay node); an exercise-device site and a
    pump site; positions from the station's centre of mass.  The rack sites
    assume the racks of scenarios/flexible_station.yaml (SIM_BSLN geometry,
    rack axes = station axes).

Writes scenarios/station_modes.h5 and scenarios/station_modes.csv in the formats
of docs/station-modes-format.md, and prints the station's mass and inertia about
its CM (station.mass, station.inertia of scenarios/flexible_station.yaml), the
racks' positions for that file, the checks (orthonormality in the FE mass
matrix, rigid modes removed) and how far each kept mode is from rigid over each
rack's attachments.

Run: /usr/bin/python3 scripts/make_station_modes.py [OUTPUT_DIR]   (numpy, scipy, h5py)
"""
import os
import sys

import h5py
import numpy as np
import scipy.linalg

N_KEEP = 24          # elastic modes kept
F_MIN, F_MAX = 0.1, 5.0  # [Hz] band the kept modes must lie in
ZETA_LOW, ZETA_HIGH = 0.005, 0.02


FT, IN = 0.3048, 0.0254
# The racks of scenarios/flexible_station.yaml: CM in the finite-element model's
# coordinates [m] (rack axes = station axes), and the module beam node each
# rack's bay hangs off.
RACKS = [("a", np.array([10.111, -0.996, 3.238]), 10), ("b", np.array([20.111, 1.204, 3.238]), 20)]
# The umbilical centroid from the rack CM (umbilicals[].point, SIM_BSLN, Appendix B) [m].
UMBILICAL_POINT = np.array([-0.363, -0.342, -2.42]) * FT
# The lower (pushrod) end of each ARIS actuator from the rack CM [m]: the thesis's
# rend less its modtocg offset (src/aris/geometry.cpp, thesis_geometry_spec).
_MODTOCG_IN = np.array([0.14, 57.142, 0.278])
ARIS_LOWER_ENDS = (np.array([[-17.8, 67.5, -42.6], [-18.6, 48.4, -42.4], [17.8, 67.5, -42.6], [18.6, 48.4, -42.4],
                             [0.9, 59.6, -40.2], [-0.9, 59.6, -40.2], [10.7, 72.4, 39.3], [-10.7, 72.4, 39.3]])
                   - _MODTOCG_IN) * IN
BAY_COLUMNS = (-0.5, 0.0, 0.5)   # bay grid across the rack (x) from its CM [m]: 1 m wide
BAY_ROWS = (-1.0, 0.0, 1.0)      # bay grid along the rack's height (z) [m]: 2 m tall
BAY_NODE_MASS, BAY_NODE_INERTIA = 40.0, 2.0   # [kg], [kg m^2] per bay node


def tube(r, t, E=70e9, G=27e9):
    """Section of a thin-walled aluminium tube of mean radius r and wall t [m]."""
    I = np.pi * r**3 * t
    return dict(E=E, G=G, A=2 * np.pi * r * t, Iy=I, Iz=I, J=2 * I)


BAY_FRAME = tube(0.02, 0.002)
BAY_STANDOFF = tube(0.04, 0.003)


def frame_element(E, G, A, Iy, Iz, J, L):
    """12x12 stiffness of a 3-D Euler-Bernoulli beam element in its local axes
    (x along the element); DOFs per node [ux, uy, uz, rx, ry, rz]."""
    k = np.zeros((12, 12))
    ea, gj = E * A / L, G * J / L
    for (i, j, v) in [(0, 0, ea), (0, 6, -ea), (6, 6, ea), (3, 3, gj), (3, 9, -gj), (9, 9, gj)]:
        k[i, j] = k[j, i] = v
    # bending in the x-y plane (uy, rz) with Iz, in the x-z plane (uz, ry) with Iy
    for (u, r, I, s) in [(1, 5, Iz, 1.0), (2, 4, Iy, -1.0)]:
        a = E * I / L**3
        ids = [u, r, u + 6, r + 6]
        kb = a * np.array([[12, 6 * L * s, -12, 6 * L * s],
                           [6 * L * s, 4 * L * L, -6 * L * s, 2 * L * L],
                           [-12, -6 * L * s, 12, -6 * L * s],
                           [6 * L * s, 2 * L * L, -6 * L * s, 4 * L * L]])
        for p in range(4):
            for q in range(4):
                k[ids[p], ids[q]] += kb[p, q]
    return k


def rotation_to_local(d):
    """3x3 matrix taking global components to the element's local axes (local x along d)."""
    ex = d / np.linalg.norm(d)
    ref = np.array([0.0, 0.0, 1.0]) if abs(ex[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    ey = np.cross(ref, ex)
    ey /= np.linalg.norm(ey)
    ez = np.cross(ex, ey)
    return np.vstack([ex, ey, ez])


def build():
    nodes = []   # positions [m]
    mass = []    # lumped mass [kg]
    inertia = []  # lumped rotary inertia, diagonal in station axes [kg m^2]
    elements = []  # (node a, node b, section)

    # sections: E [Pa], G [Pa], A [m^2], Iy, Iz [m^4], J [m^4] of an equivalent beam
    truss = dict(E=70e9, G=27e9, A=0.02, Iy=0.012, Iz=0.012, J=0.010)
    module = dict(E=70e9, G=27e9, A=0.10, Iy=0.30, Iz=0.30, J=0.50)

    def add(p, m, I):
        nodes.append(np.array(p, dtype=float))
        mass.append(m)
        inertia.append(np.array(I, dtype=float))
        return len(nodes) - 1

    # truss along y: 11 nodes, -50 .. 50 m; arrays at the ends
    truss_ids = []
    for i in range(11):
        y = -50.0 + 10.0 * i
        m, I = 14.0e3, [1.2e5, 0.3e5, 1.2e5]
        if i in (0, 10):  # a solar-array wing at each end: 30 t of panels spanning ~30 m, on a 7 t segment
            m, I = 30.0e3 + 7.0e3, [3.0e6, 3.5e6, 0.6e6]
        truss_ids.append(add([0.0, y, 0.0], m, I))
    for a, b in zip(truss_ids[:-1], truss_ids[1:]):
        elements.append((a, b, truss))
    centre = truss_ids[5]
    # modules along x: -30 .. 40 m, crossing the truss at its centre (x = 0)
    module_ids = {0: centre}
    for x in [-30, -20, -10, 10, 20, 30, 40]:
        module_ids[x] = add([float(x), 0.0, 2.5 if x != 0 else 0.0], 18.0e3, [0.4e5, 1.7e5, 1.7e5])
    mass[centre] += 18.0e3  # the node module at the crossing
    inertia[centre] += np.array([0.4e5, 1.7e5, 1.7e5])
    chain = [module_ids[x] for x in [-30, -20, -10, 0, 10, 20, 30, 40]]
    for a, b in zip(chain[:-1], chain[1:]):
        elements.append((a, b, module))

    # a rack bay at each rack site: a 3 x 3 grid in the plane of the rack's
    # umbilical centroid (y), centred on the rack CM in x and z; beams along its
    # rows and columns; four standoffs from its corners to the module node
    bays = {}
    for name, cm, module_x in RACKS:
        y = cm[1] + UMBILICAL_POINT[1]
        grid = {}
        for i, dx in enumerate(BAY_COLUMNS):
            for j, dz in enumerate(BAY_ROWS):
                grid[(i, j)] = add([cm[0] + dx, y, cm[2] + dz], BAY_NODE_MASS, [BAY_NODE_INERTIA] * 3)
        for i in range(3):
            for j in range(2):
                elements.append((grid[(i, j)], grid[(i, j + 1)], BAY_FRAME))
                elements.append((grid[(j, i)], grid[(j + 1, i)], BAY_FRAME))
        for corner in [(0, 0), (2, 0), (0, 2), (2, 2)]:
            elements.append((grid[corner], module_ids[module_x], BAY_STANDOFF))
        bays[name] = grid

    n = len(nodes)
    K = np.zeros((6 * n, 6 * n))
    M = np.zeros((6 * n, 6 * n))
    for a, b, s in elements:
        d = nodes[b] - nodes[a]
        L = np.linalg.norm(d)
        R = rotation_to_local(d)
        T = scipy.linalg.block_diag(R, R, R, R)
        ke = T.T @ frame_element(s["E"], s["G"], s["A"], s["Iy"], s["Iz"], s["J"], L) @ T
        ids = list(range(6 * a, 6 * a + 6)) + list(range(6 * b, 6 * b + 6))
        K[np.ix_(ids, ids)] += ke
    for i in range(n):
        M[6 * i:6 * i + 3, 6 * i:6 * i + 3] = mass[i] * np.eye(3)
        M[6 * i + 3:6 * i + 6, 6 * i + 3:6 * i + 6] = np.diag(inertia[i])
    return np.array(nodes), np.array(mass), np.array(inertia), K, M, truss_ids, module_ids, bays


def nearest(nodes, ids, p):
    """The finite-element node of `ids` nearest to the point p."""
    return min(ids, key=lambda i: np.linalg.norm(nodes[i] - p))


def output_sites(nodes, truss_ids, module_ids, bays):
    """(name, FE node, offset from it [m]) of every output site."""
    sites = []
    for name, cm, _ in RACKS:
        grid = bays[name]
        sites.append(("rack_site_" + name, grid[(1, 1)], np.zeros(3)))   # the bay centre: the rack's node
    sites += [
        ("exercise", module_ids[-20], np.array([0.0, 0.0, 1.0])),      # an exercise device on the deck, aft module
        ("pump", truss_ids[8], np.array([0.0, 0.0, -1.0])),            # a coolant pump on the starboard truss
    ]
    for name, cm, _ in RACKS:   # the umbilical's utility panel, on the bay's bottom-centre node
        p = cm + UMBILICAL_POINT
        i = bays[name][(1, 0)]
        sites.append(("umbilical_" + name, i, p - nodes[i]))
    name, cm, _ = RACKS[0]      # rack_a's ARIS actuators: each lower end on its nearest bay node
    for j, end in enumerate(ARIS_LOWER_ENDS):
        p = cm + end
        i = nearest(nodes, bays[name].values(), p)
        sites.append(("aris_%s_%d" % (name, j + 1), i, p - nodes[i]))
    return sites


def skew(r):
    return np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])


def non_rigid_fraction(names, positions, shapes, rack):
    """Per kept mode: how far the motion of a rack's attachments is from rigid.
    The largest |u_s - (u_c + theta_c x (r_s - r_c))| over the rack's umbilical
    and actuator sites s, c its own node (rack_site_X, what rigid_patch moves
    them with), over the largest translation among those sites."""
    c = names.index("rack_site_" + rack)
    own = [i for i, n in enumerate(names) if n == "umbilical_" + rack or n.startswith("aris_%s_" % rack)]
    out = []
    for k in range(shapes.shape[0]):
        uc, tc = shapes[k, c, 0:3], shapes[k, c, 3:6]
        dev = max(np.linalg.norm(shapes[k, i, 0:3] - uc - np.cross(tc, positions[i] - positions[c])) for i in own)
        scale = max(np.linalg.norm(shapes[k, i, 0:3]) for i in own + [c])
        out.append(dev / scale if scale > 0 else 0.0)
    return np.array(out)


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenarios")
    nodes, mass, inertia, K, M, truss_ids, module_ids, bays = build()
    n = len(nodes)
    total = mass.sum()
    cm = (mass[:, None] * nodes).sum(axis=0) / total
    J = np.zeros((3, 3))
    for i in range(n):
        r = nodes[i] - cm
        J += np.diag(inertia[i]) + mass[i] * (r @ r * np.eye(3) - np.outer(r, r))

    w2, V = scipy.linalg.eigh(K, M)
    w2 = np.where(w2 < 0, 0.0, w2)
    f = np.sqrt(w2) / (2 * np.pi)

    # the exact rigid-body fields: translations and small rotations about the CM
    Rig = np.zeros((6 * n, 6))
    for i in range(n):
        r = nodes[i] - cm
        Rig[6 * i:6 * i + 3, 0:3] = np.eye(3)
        Rig[6 * i:6 * i + 3, 3:6] = -skew(r)   # theta x r
        Rig[6 * i + 3:6 * i + 6, 3:6] = np.eye(3)
    rigid = f < 1e-3
    n_rigid = int(rigid.sum())
    assert n_rigid == 6, f"expected 6 rigid-body modes of the free-free model, found {n_rigid}"
    elastic = np.where(~rigid)[0][:N_KEEP]
    fk, Vk = f[elastic], V[:, elastic]
    assert fk[0] >= F_MIN and fk[-1] <= F_MAX, f"kept modes {fk[0]:.3f}..{fk[-1]:.3f} Hz outside {F_MIN}..{F_MAX} Hz"

    # checks: orthonormal in M, orthogonal to the rigid-body fields, K-diagonal
    ortho = np.abs(Vk.T @ M @ Vk - np.eye(N_KEEP)).max()
    rig = np.abs(Vk.T @ M @ Rig).max() / np.sqrt(np.abs(np.diag(Rig.T @ M @ Rig)).max())
    kdiag = np.abs(Vk.T @ K @ Vk - np.diag((2 * np.pi * fk) ** 2)).max() / (2 * np.pi * fk[-1]) ** 2
    print(f"finite-element model: {n} nodes, {6 * n} DOF, mass {total:.6g} kg, CM {cm.round(4).tolist()} m")
    print(f"rigid-body modes removed: {n_rigid} (frequencies below 1e-3 Hz: max {f[rigid].max():.2e} Hz)")
    print(f"rigid-body content of the kept modes: max |V^T M R| / |R|_M = {rig:.2e}")
    print(f"orthonormality in the FE mass matrix: max |V^T M V - I| = {ortho:.2e}")
    print(f"stiffness diagonal: max |V^T K V - w^2| / w_max^2 = {kdiag:.2e}")
    assert ortho < 1e-9 and rig < 1e-9 and kdiag < 1e-9
    zeta = ZETA_LOW + (ZETA_HIGH - ZETA_LOW) * (fk - fk[0]) / (fk[-1] - fk[0])

    sites = output_sites(nodes, truss_ids, module_ids, bays)
    names = [s[0] for s in sites]
    positions = np.array([nodes[i] + off - cm for _, i, off in sites])
    shapes = np.zeros((N_KEEP, len(sites), 6))
    for s, (_, i, off) in enumerate(sites):
        u = Vk[6 * i:6 * i + 3, :]
        th = Vk[6 * i + 3:6 * i + 6, :]
        shapes[:, s, 0:3] = (u + np.cross(th.T, off).T).T
        shapes[:, s, 3:6] = th.T
    shapes[np.abs(shapes) < 1e-10 * np.abs(shapes).max()] = 0.0  # round-off of the solver, not motion
    J[np.abs(J) < 1e-9 * np.abs(J).max()] = 0.0

    note = ("Illustrative modal set, not data of any real station (not ISS data): free-free finite-element frame "
            "(truss and module beam elements, two soft rack bays of tube beams on standoffs, lumped masses and "
            "rotary inertias, %.0f kg), rigid-body modes removed, "
            "first %d elastic modes, mass-normalised, damping %.1f-%.1f %%; scripts/make_station_modes.py"
            % (total, N_KEEP, 100 * ZETA_LOW, 100 * ZETA_HIGH))
    h5 = os.path.join(out_dir, "station_modes.h5")
    with h5py.File(h5, "w") as fh:
        fh.attrs["description"] = note
        fh.attrs["station_mass_kg"] = total
        fh.attrs["station_inertia_kg_m2"] = J
        fh["nodes/names"] = np.array(names, dtype=h5py.string_dtype())
        fh["nodes/positions"] = positions
        fh["nodes/positions"].attrs["units"] = "m"
        fh["modes/frequency"] = fk
        fh["modes/frequency"].attrs["units"] = "Hz"
        fh["modes/damping_ratio"] = zeta
        fh["modes/damping_ratio"].attrs["units"] = "1"
        fh["modes/shapes"] = shapes
        fh["modes/shapes"].attrs["translation_units"] = "kg^-1/2"
        fh["modes/shapes"].attrs["rotation_units"] = "rad kg^-1/2 m^-1"
    csv = os.path.join(out_dir, "station_modes.csv")
    with open(csv, "w") as fc:
        fc.write("# " + note + "\n")
        fc.write("# mass-normalised shapes: modal_mass 1 kg; node positions [m] from the station CM (station.nodes):\n")
        for nm, p in zip(names, positions):
            fc.write("#   %s: [%.6g, %.6g, %.6g]\n" % (nm, p[0], p[1], p[2]))
        fc.write("mode,frequency [Hz],damping_ratio [1],modal_mass [kg],node,translation_x [1],translation_y [1],"
                 "translation_z [1],rotation_x [rad/m],rotation_y [rad/m],rotation_z [rad/m]\n")
        for k in range(N_KEEP):
            for s, nm in enumerate(names):
                fc.write("%d,%.12g,%.6g,1,%s,%s\n" % (k + 1, fk[k], zeta[k], nm, ",".join("%.9e" % v for v in shapes[k, s])))
    print(f"kept {N_KEEP} elastic modes: {fk[0]:.4f} .. {fk[-1]:.4f} Hz, damping {zeta[0]:.3f} .. {zeta[-1]:.3f}")
    print("frequencies [Hz]: " + ", ".join("%.3f" % x for x in fk))
    print("station inertia about the CM [kg m^2]:")
    for row in J:
        print("  [" + ", ".join("%.6g" % x for x in row) + "]")
    for nm, p in zip(names, positions):
        print(f"node {nm}: position [{p[0]:.6g}, {p[1]:.6g}, {p[2]:.6g}] m")
    for name, rack_cm, _ in RACKS:
        p = rack_cm - cm
        print(f"rack_{name} CM (racks[].position): [{p[0]:.4f} m, {p[1]:.4f} m, {p[2]:.4f} m]")
    nr = {name: non_rigid_fraction(names, positions, shapes, name) for name, _, _ in RACKS}
    print("non-rigid motion over each rack's attachments (max |u - rigid transport from rack_site| / max |u|):")
    for k in range(N_KEEP):
        print("  mode %2d  %6.3f Hz  zeta %.4f  " % (k + 1, fk[k], zeta[k]) +
              "  ".join("rack_%s %.3f" % (name, nr[name][k]) for name, _, _ in RACKS))
    print(f"wrote {h5} and {csv}")


if __name__ == "__main__":
    main()
