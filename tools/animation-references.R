# Computes rgl 1.0.1's par3dinterp() and spin3d() values that test-animation.R compares
# with, in a process that loads only rgl (never rglvtk). Usage, from the top of the checkout:
#   Rscript tools/animation-references.R
options(rgl.useNULL = TRUE)
suppressPackageStartupMessages(library(rgl))
invisible(open3d())
M0 <- diag(4)
M1 <- rotationMatrix(pi/2, 1, 0, 0); M1[1:3,4] <- c(0.5, 0, 0)
M2 <- rotationMatrix(pi/3, 0, 1, 1) %*% rotationMatrix(pi/4, 0, 0, 1)
f <- par3dinterp(times = c(0, 1, 3), userMatrix = list(M0, M1, M2), zoom = c(1, 2, 0.5), FOV = c(30, 60, 10), scale = rbind(c(1,1,1), c(2,1,1), c(1,1,3)))
g <- par3dinterp(times = c(0, 1, 3), userMatrix = list(M0, M1, M2), zoom = c(1, 2, 0.5), method = "linear", extrapolate = "constant")
h <- par3dinterp(zoom = c(1, 2, 3, 1), extrapolate = "cycle")
k <- par3dinterp(zoom = c(1, 2, 3), FOV = c(10, 20, 50), extrapolate = "natural")
out <- list()
for (t in c(0, 0.5, 1, 2.2, 3, 4.5, 7)) out[[sprintf("f%g", t)]] <- f(t)[c("userMatrix","scale","zoom","FOV")]
for (t in c(0.5, 2, 5, -1)) out[[sprintf("g%g", t)]] <- g(t)[c("userMatrix","zoom")]
for (t in c(0.5, 2.5, 4.5)) out[[sprintf("h%g", t)]] <- h(t)["zoom"]
for (t in c(-1, 1.5, 4)) out[[sprintf("k%g", t)]] <- k(t)[c("zoom","FOV")]
s <- spin3d(axis = c(1, 1, 0), rpm = 7)
out$spin <- s(1.7, base = M2)$userMatrix
out$ex <- list(par3dinterp( zoom = c(1, 2, 3, 1) )(0.5)$zoom)
con <- file(file.path("tests", "testthat", "ref", "animation-rgl.R"), "w")
writeLines(c("# rgl 1.0.1's par3dinterp() and spin3d() values, computed by tools/animation-references.R in",
             "# a process that loaded only rgl; read by test-animation.R."), con)
dput(out, con, control = c("digits17", "niceNames", "showAttributes"))
close(con)
