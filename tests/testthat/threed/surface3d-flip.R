# surface3d(flip = TRUE): the front is the side facing down, so seen from above the
# flipped surface (left) shows its back style (lines) and the plain one (right) its fill.
z <- outer(seq(-1, 1, length.out = 12), seq(-1, 1, length.out = 12),
           function(x, y) 0.3 * (x^2 - y^2))
surface3d(seq(-2.2, -0.2, length.out = 12), seq(-1, 1, length.out = 12), z,
          color = "red", front = "fill", back = "lines", flip = TRUE)
surface3d(seq(0.2, 2.2, length.out = 12), seq(-1, 1, length.out = 12), z,
          color = "blue", front = "fill", back = "lines")
view3d(theta = 0, phi = 50)
