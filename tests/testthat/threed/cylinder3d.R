# A tube along a helix, capped at both ends, smoothed; and a twisted square bar.
theta <- seq(0, 4 * pi, length.out = 40)
knot <- cylinder3d(cbind(cos(theta), sin(theta), theta / 6), radius = 0.25, closed = -2)
shade3d(addNormals(knot), col = "green")
bar <- cylinder3d(cbind(0, 0, seq(-1, 1, length.out = 10)), radius = 0.3, sides = 4,
                  twist = seq(0, pi / 2, length.out = 10), closed = -2)
shade3d(translate3d(bar, 2.2, 0, 1), col = "orange")
