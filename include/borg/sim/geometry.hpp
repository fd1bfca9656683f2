// borg/sim/geometry.hpp - the plane geometry of the simulator: points,
// poses, segments, distances and ray casts.
//
// Units are metres and radians; angles are counter-clockwise from +x. All
// functions are constexpr-friendly where <cmath> allows, allocate nothing
// and throw nothing.
#pragma once

#include <cmath>
#include <numbers>

namespace borg::sim {

struct vec2 {
    double x = 0;
    double y = 0;

    friend constexpr vec2 operator+(vec2 a, vec2 b) noexcept { return {a.x + b.x, a.y + b.y}; }
    friend constexpr vec2 operator-(vec2 a, vec2 b) noexcept { return {a.x - b.x, a.y - b.y}; }
    friend constexpr vec2 operator*(vec2 a, double k) noexcept { return {a.x * k, a.y * k}; }
    friend constexpr vec2 operator*(double k, vec2 a) noexcept { return {a.x * k, a.y * k}; }
    friend constexpr bool operator==(vec2, vec2) noexcept = default;
};

[[nodiscard]] constexpr double dot(vec2 a, vec2 b) noexcept { return a.x * b.x + a.y * b.y; }
/// The z of the 3-D cross product: > 0 when b is counter-clockwise from a.
[[nodiscard]] constexpr double cross(vec2 a, vec2 b) noexcept { return a.x * b.y - a.y * b.x; }
[[nodiscard]] inline double length(vec2 a) noexcept { return std::hypot(a.x, a.y); }
[[nodiscard]] inline double distance(vec2 a, vec2 b) noexcept { return length(a - b); }
/// The unit vector at angle th.
[[nodiscard]] inline vec2 direction(double th) noexcept { return {std::cos(th), std::sin(th)}; }

/// An angle in (-pi, pi].
[[nodiscard]] inline double normalize_angle(double a) noexcept {
    constexpr double two_pi = 2 * std::numbers::pi;
    if (!std::isfinite(a)) return 0;
    a = std::remainder(a, two_pi);  // [-pi, pi]
    if (a <= -std::numbers::pi) a += two_pi;
    return a;
}

inline constexpr double deg_to_rad = std::numbers::pi / 180.0;
inline constexpr double rad_to_deg = 180.0 / std::numbers::pi;

/// A position and a heading.
struct pose2 {
    double x = 0;
    double y = 0;
    double th = 0;  // rad

    [[nodiscard]] constexpr vec2 position() const noexcept { return {x, y}; }
    /// A point given in this pose's frame (x forward, y left), in the outer frame.
    [[nodiscard]] inline vec2 to_world(vec2 local) const noexcept {
        const double c = std::cos(th), s = std::sin(th);
        return {x + c * local.x - s * local.y, y + s * local.x + c * local.y};
    }
    /// A point of the outer frame, in this pose's frame.
    [[nodiscard]] inline vec2 to_local(vec2 world) const noexcept {
        const double c = std::cos(th), s = std::sin(th);
        const double dx = world.x - x, dy = world.y - y;
        return {c * dx + s * dy, -s * dx + c * dy};
    }
    friend constexpr bool operator==(const pose2&, const pose2&) noexcept = default;
};

struct segment {
    vec2 a{};
    vec2 b{};
    friend constexpr bool operator==(const segment&, const segment&) noexcept = default;
};

/// The point of s nearest to p.
[[nodiscard]] constexpr vec2 closest_point(const segment& s, vec2 p) noexcept {
    const vec2 d = s.b - s.a;
    const double len2 = dot(d, d);
    if (len2 <= 0) return s.a;
    double t = dot(p - s.a, d) / len2;
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    return s.a + d * t;
}

[[nodiscard]] inline double distance(const segment& s, vec2 p) noexcept { return distance(closest_point(s, p), p); }

/// Where a ray from `origin` along the unit vector `dir` first meets s: the
/// distance along the ray, or a negative number if it does not meet it. A
/// ray that runs along the segment meets it at its nearer end.
[[nodiscard]] inline double ray_cast(vec2 origin, vec2 dir, const segment& s) noexcept {
    const vec2 e = s.b - s.a;
    const vec2 w = s.a - origin;
    const double denom = cross(dir, e);
    constexpr double eps = 1e-12;
    if (std::fabs(denom) < eps) {
        // Parallel. Collinear only if w is along dir too.
        if (std::fabs(cross(w, dir)) > eps) return -1;
        const double ta = dot(s.a - origin, dir);
        const double tb = dot(s.b - origin, dir);
        if (ta < 0 && tb < 0) return -1;
        if (ta < 0 || tb < 0) return 0;  // the origin lies on the segment
        return ta < tb ? ta : tb;
    }
    const double t = cross(w, e) / denom;  // along the ray
    const double u = cross(w, dir) / denom;  // along the segment, 0..1
    if (t < 0 || u < -eps || u > 1 + eps) return -1;
    return t;
}

}  // namespace borg::sim
