# Runs rglvtk's test suite against the package built from this checkout.
# Usage (from the checkout's top directory): Rscript tools/run-tests.R
# Ends with the line "N passed, N failed" and exits non-zero on failure.
# On every core: a serial build of the C++ takes several minutes.
if (!nzchar(Sys.getenv("MAKEFLAGS"))) Sys.setenv(MAKEFLAGS = paste0("-j", parallel::detectCores()))
status <- system2(file.path(R.home("bin"), "R"), c("CMD", "INSTALL", "--preclean", "."),
                  stdout = FALSE, stderr = FALSE)
if (status != 0) {
  system2(file.path(R.home("bin"), "R"), c("CMD", "INSTALL", "."))
  cat("the package did not build\n0 passed, 1 failed\n")
  quit(status = 1)
}

library(testthat)
# max_failures = Inf: testthat otherwise stops the whole run at the 10th failure, and
# the count below would leave out every file after it.
reporter <- testthat::ProgressReporter$new(show_praise = FALSE, max_failures = Inf)
results <- testthat::test_dir("tests/testthat", package = "rglvtk", load_package = "installed",
                              reporter = reporter, stop_on_failure = FALSE)
df <- as.data.frame(results)
passed <- sum(df$passed)
failed <- sum(df$failed) + sum(df$error)
skipped <- sum(df$skipped)
cat(sprintf("\n%d passed, %d failed%s\n", passed, failed,
            if (skipped > 0) sprintf(", %d skipped", skipped) else ""))
quit(status = if (failed > 0) 1 else 0)
