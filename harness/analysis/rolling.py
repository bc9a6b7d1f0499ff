"""Analytical oracle of rolling resistance: a sphere rolling on a plane stops (MODEL.md §9.3).

A solid sphere (mass m, radius R, I = 2/5 m R^2) rolls on a plane at centre speed v0 and
spin w0, its contact point (nearly) at rest. The model's arm a of the contact point
(MODEL.md §1: R - delta/2 with the `liggghts` arms, R with the `lammps` arms) makes the
rolling constraint v = a w. The rolling torque has the constant magnitude M = mu_r F R
(cdt: F = k_n delta, the elastic normal force; epsd2 once its spring is at the limit:
F = |F_n|, the same at rest) and opposes w. Friction passes through the contact point,
so the angular momentum about it, L = I w + m a v (L0 = I w0 + m a v0), falls at the
rate M alone; rolling without slip, L = (I + m a^2) w:

    stop time   t_s = L0 / M
    distance    s   = a w_r t_s / 2,  w_r = L0 / (I + m a^2)
                    = v0^2 (I + m a^2) / (2 a mu_r F R)  for w0 = v0 / a
                    -> 7 v0^2 / (10 mu_r g) for a = R, F = m g (the closed form of the issue)
    dissipated  M w_r t_s / 2 = 1/2 (I + m a^2) w_r^2: all the kinetic energy (diss_rolling)

Neglected: the tangential spring's extension (F_t / k_t with F_t = m dv/dt, a few nm), and
the slip that brings v0, w0 to v = a w when they start apart.
"""


def rolling_stop(v0, w0, radius, mass, arm, mu_r, normal_force):
    """Stop distance, stop time and the energy the rolling torque dissipates, of a solid sphere rolling
    at centre speed v0 and spin w0 on a plane, pressed on it by `normal_force`, with the contact arm `arm`."""
    inertia = 0.4 * mass * radius * radius
    torque = mu_r * normal_force * radius
    effective = inertia + mass * arm * arm
    momentum = inertia * w0 + mass * arm * v0
    w_roll = momentum / effective
    t_stop = momentum / torque
    return {"distance": 0.5 * arm * w_roll * t_stop, "stop_time": t_stop,
            "dissipated": 0.5 * effective * w_roll * w_roll}
