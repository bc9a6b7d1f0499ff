"""Analytical oracles of a sphere and a moving plane (MODEL.md §7.8).

Belt (a plane translating in its own plane at velocity U, gravity pressing the
sphere onto it), a solid sphere (I = 2/5 m R^2) set on it at rest. While the
contact point slips, friction gives the centre the impulse J and the spin the
angular impulse R J; with u = R w the surface speed in the sense that moves the
contact point with the belt:
    m v = J,   (2/5) m u = J        ->  u = 5/2 v
slip ends when the contact point moves with the belt, v + u = U:
    v = 2/7 U,   u = R w = 5/7 U
    work of the belt  W = U J = U m v = 2/7 m U^2
    kinetic energy    1/2 m v^2 + 1/2 I w^2 = 1/2 m (4/49 + 10/49) U^2 = 1/7 m U^2 = W / 2
so half the belt's work is dissipated by friction, whatever the friction
coefficient (it sets only how long the slip lasts: U / (7/2 mu g)).

Normal impact on a plane approaching at speed U: in the plane's frame the
sphere approaches at v0 + U and leaves at e (v0 + U) (the contact law is
Galilean invariant), so in the lab frame it leaves at e (v0 + U) + U.
"""


def belt_rolling(speed):
    """The final centre speed, R w, and the work and the dissipation per unit mass and U^2 of a
    solid sphere set at rest on a belt moving at `speed`."""
    return {"centre_speed": 2.0 / 7.0 * speed, "surface_speed": 5.0 / 7.0 * speed,
            "work_per_mass": 2.0 / 7.0 * speed * speed, "dissipated_per_mass": 1.0 / 7.0 * speed * speed}


def approaching_wall_rebound(approach_speed, wall_speed, restitution):
    """The rebound speed along the normal, in the lab frame, of a sphere that meets at `approach_speed`
    (towards the plane, in the lab frame) a plane that moves towards it at `wall_speed`."""
    relative = approach_speed + wall_speed
    return restitution * relative + wall_speed
