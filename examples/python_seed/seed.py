"""The seed's strapdown step in plain Python (NOTES.md; the same equations as examples/eigen_seed), the way a
team hands a Python mechanization to strapbench.report(..., external={"python-seed": mechanize}) and
strapbench.gate_accuracy (examples/README.md). It imports nothing of strapbench: the arrays' columns are all
it shares with it.

  mechanize(imu, init) -> nav
    imu   (S, 7): t [s], dtheta_xyz [rad], dvel_xyz [m/s] per sample (t: the sample's end)
    init  (10,): t [s], lat, lon [deg], h [m], vN, vE, vD [m/s], roll, pitch, yaw [deg]
    nav   (S, 10): the same columns after each update (one sample per update)

Scalars and the math module per step, not numpy: numpy's per-call cost exceeds a 3-vector's arithmetic.
"""
import math

import numpy as np

# WGS84 (NIMA TR8350.2, 3rd ed., tables 3.1 and 3.4; eq. 4-1 and 4-3 for gravity): the published digits.
A = 6378137.0
F = 1.0 / 298.257223563
E2 = F * (2.0 - F)
B = A * (1.0 - F)
OMEGA_E = 7.292115e-5
GM = 3.986004418e14
GAMMA_E = 9.7803253359
SOMIGLIANA_K = 0.00193185265241
M = OMEGA_E * OMEGA_E * A * A * B / GM
DEG = math.pi / 180.0


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def quat_mul(p, q):
    """Hamilton product, (w, x, y, z)."""
    return (p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
            p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
            p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
            p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0])


def rotvec_quat(phi):
    angle = math.sqrt(phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2])
    if angle < 1e-300:
        return (1.0, 0.0, 0.0, 0.0)
    s = math.sin(0.5 * angle) / angle
    return (math.cos(0.5 * angle), phi[0] * s, phi[1] * s, phi[2] * s)


def dcm(q):
    """C_b^n of q_bn."""
    w, x, y, z = q
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
            (2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
            (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)))


def from_euler(roll, pitch, yaw):
    """q_bn of roll, pitch, yaw [rad] (z-y-x)."""
    return quat_mul(quat_mul((math.cos(0.5 * yaw), 0.0, 0.0, math.sin(0.5 * yaw)),
                             (math.cos(0.5 * pitch), 0.0, math.sin(0.5 * pitch), 0.0)),
                    (math.cos(0.5 * roll), math.sin(0.5 * roll), 0.0, 0.0))


def to_euler(q):
    C = dcm(q)
    return (math.atan2(C[2][1], C[2][2]), math.asin(max(-1.0, min(1.0, -C[2][0]))), math.atan2(C[1][0], C[0][0]))


def r_m(lat):
    s = math.sin(lat)
    return A * (1 - E2) / (1 - E2 * s * s) ** 1.5


def r_n(lat):
    s = math.sin(lat)
    return A / math.sqrt(1 - E2 * s * s)


def gravity(lat, h):
    """WGS84 normal gravity: Somigliana's closed form and TR8350.2's second-order height expansion."""
    s2 = math.sin(lat) ** 2
    g0 = GAMMA_E * (1 + SOMIGLIANA_K * s2) / math.sqrt(1 - E2 * s2)
    return g0 * (1 - 2 / A * (1 + F + M - 2 * F * s2) * h + 3 * h * h / (A * A))


def w_in(lat, h, v):
    """w_ie^n + w_en^n and w_ie^n at (lat, h) for the velocity v_n."""
    rn = r_n(lat) + h
    w_ie = (OMEGA_E * math.cos(lat), 0.0, -OMEGA_E * math.sin(lat))
    w_en = (v[1] / rn, -v[0] / (r_m(lat) + h), -v[1] * math.tan(lat) / rn)
    return w_ie, w_en


def mechanize(imu, init, coning=True):
    """Every update of `imu` from `init` (module docstring); coning=False drops the coning term."""
    t0, lat, lon, h = init[0], init[1] * DEG, init[2] * DEG, init[3]
    v = (init[4], init[5], init[6])
    q = from_euler(init[7] * DEG, init[8] * DEG, init[9] * DEG)
    lat_p, h_p, v_p, dt_p = lat, h, v, 1.0
    dth_p, dv_p = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    out = np.empty((len(imu), 10))
    t_prev = t0
    for k, row in enumerate(imu.tolist()):
        t, dth, dvl = row[0], (row[1], row[2], row[3]), (row[4], row[5], row[6])
        dt = t - t_prev
        t_prev = t
        # Mid-point extrapolation from the two previous epochs.
        r = 0.5 * dt / dt_p
        lat_m, h_m = lat + (lat - lat_p) * r, h + (h - h_p) * r
        v_m = tuple(v[i] + (v[i] - v_p[i]) * r for i in range(3))
        # Velocity: rotation and sculling, the navigation frame's rotation over the update, gravity/Coriolis.
        w_ie, w_en = w_in(lat_m, h_m, v_m)
        zm = tuple((w_ie[i] + w_en[i]) * dt for i in range(3))
        rot, scul1, scul2 = cross(dth, dvl), cross(dth_p, dvl), cross(dv_p, dth)
        dv_b = tuple(dvl[i] + 0.5 * rot[i] + (scul1[i] + scul2[i]) / 12.0 for i in range(3))
        C = dcm(q)
        dv_n = tuple(C[i][0] * dv_b[0] + C[i][1] * dv_b[1] + C[i][2] * dv_b[2] for i in range(3))
        dv_f = (dv_n[0] + 0.5 * zm[2] * dv_n[1] - 0.5 * zm[1] * dv_n[2],
                -0.5 * zm[2] * dv_n[0] + dv_n[1] + 0.5 * zm[0] * dv_n[2],
                0.5 * zm[1] * dv_n[0] - 0.5 * zm[0] * dv_n[1] + dv_n[2])
        cor = cross(tuple(2 * w_ie[i] + w_en[i] for i in range(3)), v_m)
        g = (0.0, 0.0, gravity(lat_m, h_m))
        v_new = tuple(v[i] + dv_f[i] + (g[i] - cor[i]) * dt for i in range(3))
        # Attitude: rotation vector with the coning term, the navigation frame's rotation at t_{k-1}.
        if coning:
            c = cross(dth_p, dth)
            phi = tuple(dth[i] + c[i] / 12.0 for i in range(3))
        else:
            phi = dth
        w_ie0, w_en0 = w_in(lat, h, v)
        zeta = tuple(-(w_ie0[i] + w_en0[i]) * dt for i in range(3))
        q = quat_mul(quat_mul(rotvec_quat(zeta), q), rotvec_quat(phi))
        n = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
        q = (q[0] / n, q[1] / n, q[2] / n, q[3] / n)
        # Position: h, then lat, then lon.
        v_bar = tuple(0.5 * (v[i] + v_new[i]) for i in range(3))
        h_new = h - v_bar[2] * dt
        h_bar = 0.5 * (h_new + h)
        lat_new = lat + v_bar[0] * dt / (r_m(lat_m) + h_bar)
        lat_bar = 0.5 * (lat_new + lat)
        lon = lon + v_bar[1] * dt / ((r_n(lat_bar) + h_bar) * math.cos(lat_bar))
        dth_p, dv_p, v_p, lat_p, h_p, dt_p = dth, dvl, v, lat, h, dt
        v, lat, h = v_new, lat_new, h_new
        e = to_euler(q)
        out[k] = (t, lat / DEG, lon / DEG, h, v[0], v[1], v[2], e[0] / DEG, e[1] / DEG, e[2] / DEG)
    return out


def mechanize_no_coning(imu, init):
    """The regression the accuracy gate must catch: the same step without its coning term."""
    return mechanize(imu, init, coning=False)
