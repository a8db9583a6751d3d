# Contour lines in z over a volcano drawn with polygon_offset, and lines of x on it.
z <- 2 * volcano[seq(1, 87, by = 2), seq(1, 61, by = 2)]
x <- 20 * seq_len(nrow(z))
y <- 20 * seq_len(ncol(z))
id <- persp3d(x, y, z, aspect = "iso", axes = FALSE, box = FALSE, xlab = "", ylab = "",
              zlab = "", col = "lightblue", polygon_offset = 1)
contourLines3d(id, nlevels = 8, col = "black")
contourLines3d(id, fn = "x", levels = c(300, 600), col = "red")
