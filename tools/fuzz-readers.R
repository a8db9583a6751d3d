# A mutation fuzzer for rglvtk's file readers (issue 31): readPLY(),
# readSTL() (ASCII and binary), readOBJ() and the PNG reader textures go
# through. It starts from valid seed files, damages them as a careless
# writer, a failing disk or an attacker would (bit flips, inserted,
# deleted and duplicated bytes and lines, truncation, absurd numbers,
# lines spliced from other seeds), and reads each result in this process
# inside tryCatch(). Every read must give a value or an error naming the
# file; a crash ends the run, with the file that caused it left in OUT.
#   Rscript tools/fuzz-readers.R [N [SEED [OUT]]]   # N mutated files per reader
# Under ASan and UBSan (R CMD INSTALL of an instrumented build):
#   RGLVTK_SANITIZE_SCRIPT=tools/fuzz-readers.R RGLVTK_SANITIZE_ARGS=10000 \
#     sh tools/sanitize.sh /tmp/rglvtk-asan
# Prints, per reader, how many files were read, refused with an error
# naming the file, refused otherwise (a bug), and the slowest read.

args <- commandArgs(trailingOnly = TRUE)
n <- if (length(args) >= 1) as.integer(args[1]) else 1000L
seed <- if (length(args) >= 2) as.integer(args[2]) else 31L
out <- if (length(args) >= 3) args[3] else file.path(tempdir(), "fuzz-readers")
dir.create(out, recursive = TRUE, showWarnings = FALSE)
suppressPackageStartupMessages(library(rglvtk))
set.seed(seed)

# The checkout's seed corpus (tools/untrusted-corpus.R writes it).
corpus <- file.path("tests", "testthat", "ref", "untrusted")
if (!dir.exists(corpus)) stop("run from the checkout's top (", corpus, " is missing)")
seed_bytes <- function(name) readBin(file.path(corpus, name), "raw", file.size(file.path(corpus, name)))
png_seed <- system.file("textures", "particle.png", package = "rglvtk")

readers <- list(
  ply_ascii = list(ext = "ply", seeds = c("valid-ascii.ply", "face-before-vertex.ply",
                                          "element-before-face-texcoords.ply", "element-no-properties.ply"),
                   read = function(f) readPLY(f)),
  ply_binary = list(ext = "ply", seeds = c("valid-binary-le.ply", "valid-binary-be.ply",
                                           "element-before-face-texcoords-binary.ply",
                                           "face-before-vertex-binary.ply"),
                    read = function(f) readPLY(f)),
  stl_ascii = list(ext = "stl", seeds = "valid-ascii.stl", read = function(f) readSTL(f, plot = FALSE)),
  stl_binary = list(ext = "stl", seeds = "valid-binary.stl", read = function(f) readSTL(f, plot = FALSE)),
  obj = list(ext = "obj", seeds = "valid-obj.txt", read = function(f) readOBJ(f)),
  png = list(ext = "png", seeds = png_seed, read = function(f) rglvtk:::rglvtk_test_read_png(f)))

seeds <- lapply(readers, function(r) {
  lapply(r$seeds, function(s) if (file.exists(s)) readBin(s, "raw", file.size(s)) else seed_bytes(s))
})
all_lines <- unlist(lapply(unlist(seeds[names(seeds) != "png"], recursive = FALSE), function(b) {
  strsplit(rawToChar(b[b != as.raw(0)]), "\n", fixed = TRUE, useBytes = TRUE)[[1]]
}))

odd_numbers <- c("0", "-1", "1e1", "0x3", "2147483647", "2147483648", "4294967295", "4294967296",
                 "-2147483648", "99999999999999999999", "1e308", "1e-400", "nan", "inf", "-inf", "1.5",
                 "+", "-", "", "3 4", "1/2/3", "//", "1//1")
odd_ints <- list(as.raw(c(0xff, 0xff, 0xff, 0xff)), as.raw(c(0xff, 0xff, 0xff, 0x7f)),
                 as.raw(c(0, 0, 0, 0x80)), as.raw(c(0, 0, 0, 0)), as.raw(c(0xfe, 0xff, 0xff, 0xff)))

pos <- function(b) if (length(b)) sample.int(length(b), 1) else 1L
as_lines <- function(b) strsplit(rawToChar(b[b != as.raw(0)]), "\n", fixed = TRUE, useBytes = TRUE)[[1]]
from_lines <- function(l) charToRaw(paste0(paste(l, collapse = "\n"), "\n"))

mutations <- list(
  flip = function(b) {
    k <- sample(length(b), min(length(b), sample(1:4, 1)))
    b[k] <- xor(b[k], as.raw(2^sample(0:7, length(k), TRUE)))
    b
  },
  set_byte = function(b) {
    k <- sample(length(b), min(length(b), sample(1:8, 1)))
    b[k] <- as.raw(sample(0:255, length(k), TRUE))
    b
  },
  insert = function(b) append(b, as.raw(sample(0:255, sample(1:16, 1), TRUE)), after = pos(b) - 1),
  delete = function(b) {
    i <- pos(b)
    b[-(i:min(length(b), i + sample(0:15, 1)))]
  },
  truncate = function(b) b[seq_len(pos(b) - 1)],
  duplicate_bytes = function(b) {
    i <- pos(b)
    append(b, b[i:min(length(b), i + sample(0:63, 1))], after = i)
  },
  duplicate_line = function(b) {
    l <- as_lines(b)
    if (length(l) < 2) return(b)
    i <- sample(min(length(l), 20), 1)   # mostly header lines
    from_lines(append(l, rep(l[i], sample(1:3, 1)), after = i))
  },
  delete_line = function(b) {
    l <- as_lines(b)
    if (length(l) < 2) return(b)
    from_lines(l[-sample(length(l), 1)])
  },
  splice_line = function(b) {
    l <- as_lines(b)
    if (!length(l)) return(b)
    l[sample(length(l), 1)] <- sample(all_lines, 1)
    from_lines(l)
  },
  odd_number = function(b) {
    text <- rawToChar(b[b != as.raw(0)])
    at <- gregexpr("[0-9.eE+-]+", text, useBytes = TRUE)[[1]]
    if (at[1] < 0) return(b)
    k <- sample(length(at), 1)
    s <- at[k]
    e <- s + attr(at, "match.length")[k]
    b <- charToRaw(text)
    c(b[seq_len(s - 1)], charToRaw(sample(odd_numbers, 1)), b[seq(e, length.out = length(b) - e + 1)])
  },
  odd_int32 = function(b) {
    if (length(b) < 4) return(b)
    i <- sample(length(b) - 3, 1)
    b[i + 0:3] <- odd_ints[[sample(length(odd_ints), 1)]]
    b
  },
  long_line = function(b) append(b, charToRaw(paste0(strrep("9", sample(c(10, 5000, 70000), 1)), "\n")),
                                 after = pos(b) - 1),
  blank_line = function(b) {
    l <- as_lines(b)
    from_lines(append(l, "", after = sample(0:min(length(l), 12), 1)))
  })

# The text mutations make no sense for a PNG's compressed bytes.
binary_only <- c("flip", "set_byte", "insert", "delete", "truncate", "duplicate_bytes", "odd_int32")

mutate <- function(b, kinds) {
  for (k in sample(kinds, sample(1:3, 1), replace = TRUE)) {
    b2 <- tryCatch(mutations[[k]](b), error = function(e) b)
    if (length(b2)) b <- b2
  }
  b
}

results <- list()
started <- Sys.time()
for (name in names(readers)) {
  r <- readers[[name]]
  kinds <- if (name == "png") binary_only else names(mutations)
  path <- file.path(out, paste0("current-", name, ".", r$ext))
  counts <- c(read = 0, error = 0, unnamed = 0, interrupted = 0)
  slowest <- 0
  unnamed <- character()
  t0 <- Sys.time()
  for (i in seq_len(n)) {
    bytes <- mutate(seeds[[name]][[sample(length(seeds[[name]]), 1)]], kinds)
    writeBin(bytes, path)
    t <- system.time(outcome <- tryCatch({
      suppressWarnings(r$read(path))
      "read"
    }, error = function(e) {
      # Every reader's errors name the file: 'con' ("path") or the texture 'path'.
      if (grepl(path, conditionMessage(e), fixed = TRUE)) "error" else {
        unnamed <<- c(unnamed, conditionMessage(e))
        file.copy(path, file.path(out, sprintf("unnamed-%s-%d.%s", name, i, r$ext)))
        "unnamed"
      }
    }, interrupt = function(e) "interrupted"), gcFirst = FALSE)[["elapsed"]]
    counts[outcome] <- counts[outcome] + 1
    if (t > slowest) {
      slowest <- t
      file.copy(path, file.path(out, paste0("slowest-", name, ".", r$ext)), overwrite = TRUE)
    }
  }
  seconds <- as.numeric(difftime(Sys.time(), t0, units = "secs"))
  results[[name]] <- c(files = n, counts, slowest_s = round(slowest, 3), seconds = round(seconds, 1))
  cat(sprintf("%-10s %6d files: %6d read, %6d errors naming the file, %d other errors, %d interrupted; slowest %.3f s; %.0f s\n",
              name, n, counts[["read"]], counts[["error"]], counts[["unnamed"]], counts[["interrupted"]],
              slowest, seconds))
  for (m in utils::head(unique(unnamed), 5)) cat("   not naming the file:", m, "\n")
  unlink(path)
}
total <- as.numeric(difftime(Sys.time(), started, units = "secs"))
cat(sprintf("%d files in %.0f s (seed %d); slowest inputs kept in %s\n",
            n * length(readers), total, seed, out))
saveRDS(do.call(rbind, results), file.path(out, "counts.rds"))
