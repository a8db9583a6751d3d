# After rgl 0.64-13 man/viewpoint.Rd (the animated round trip) and man/snapshot.Rd (an
# animation written frame by frame): a colour cube is toured from theta = 1 to 360 while
# phi rises to 90, then a few frames are saved as PNG files, then the last view is set
# with a narrower field of view.
# Exercises: rgl.clear(); rgl.quads with per-vertex colours; 360 rgl.viewpoint(i, i/4)
# calls; rgl.viewpoint(i, 20) with rgl.snapshot(filename, fmt = "png") (classic
# argument name); rgl.viewpoint(theta =, phi =, fov =).

rgl.clear()
# The six faces of the cube [-1, 1]^3, counter-clockwise seen from outside, each corner
# coloured by its position.
face <- rbind(c(1, 2, 4, 3), c(5, 7, 8, 6), c(1, 5, 6, 2), c(3, 4, 8, 7),
              c(1, 3, 7, 5), c(2, 6, 8, 4))
corners <- as.matrix(expand.grid(x = c(-1, 1), y = c(-1, 1), z = c(-1, 1)))
k <- as.vector(t(face))
rgl.quads(corners[k, 1], corners[k, 2], corners[k, 3],
          color = rgb((corners[k, 1] + 1) / 2, (corners[k, 2] + 1) / 2,
                      (corners[k, 3] + 1) / 2))

for (i in 1:360) {
  rgl.viewpoint(i, i / 4)
}

frames <- file.path(tempdir(), sprintf("classic-pic%02d.png", 1:4))
for (i in 1:4) {
  rgl.viewpoint(10 * i, 20)
  rgl.snapshot(frames[i], fmt = "png")
}
stopifnot(all(file.exists(frames)))
unlink(frames)

rgl.viewpoint(theta = 35, phi = 25, fov = 40)
