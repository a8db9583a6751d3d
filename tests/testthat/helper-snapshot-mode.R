# Picture tests read a PNG right after rgl.snapshot() inside one call, where
# no flush point of a background write (R/snapshot.R) lies between: here
# snapshots are written before rgl.snapshot() returns. test-snapshot.R turns
# background writing on for its own tests of it; subprocesses (Rscript) keep
# the default.
options(rglvtk.snapshot.background = FALSE)
