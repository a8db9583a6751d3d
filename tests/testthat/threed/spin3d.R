# Spheres seen after spin3d() has turned the view for 2.5 s at 6 rpm about (1, 1, 0), then
# zoomed and narrowed by par3dinterp() at t = 1.5: the values play3d() would set.
x <- c(-1, 1, 0, 0)
y <- c(0, 0, 1, -1)
z <- c(0, 0, 0.5, -0.5)
spheres3d(x, y, z, radius = 0.4, color = c("red", "green", "blue", "orange"))
spin <- spin3d(axis = c(1, 1, 0), rpm = 6)
par3d(spin(2.5)[c("userMatrix")])
interp <- par3dinterp(times = c(0, 1, 2), zoom = c(1, 0.6, 0.8), FOV = c(60, 40, 30))
par3d(interp(1.5)[c("zoom", "FOV")])
