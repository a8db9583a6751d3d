# bbox3d() as in rgl's example: a filled translucent box, black ticks at pretty values.
x <- c(-1.3, 2.1, 0.4, -0.6, 1.8)
y <- c(0.2, -1.7, 2.4, 1.1, -0.3)
z <- c(-2.2, 0.6, 1.4, -0.8, 2.3)
points3d(x, y, z, size = 5)
bbox3d(color = c("#333377", "black"), emission = "#333377", specular = "#3333FF",
       shininess = 5, alpha = 0.8)
