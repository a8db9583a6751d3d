# rgl.snapshot() and rgl.postscript() never damage the file they write:
# src/device/AtomicFile.h says what happens to each kind of target.

is_root <- function() identical(unname(Sys.info()[["effective_user"]]), "root")

# stat(1) of a path without following a symbolic link: inode, links, mode,
# owner and file type.
stat_of <- function(path) {
  out <- system2("stat", c("-c", shQuote("%i %h %a %U %F"), shQuote(path)), stdout = TRUE)
  parts <- strsplit(out, " ", fixed = TRUE)[[1]]
  list(inode = parts[1], links = as.integer(parts[2]), mode = parts[3], owner = parts[4],
       type = paste(parts[-(1:4)], collapse = " "))
}

is_png <- function(path) {
  identical(readBin(path, "raw", 8), as.raw(c(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a)))
}

local_dir <- function(env = parent.frame()) {
  dir <- tempfile("rglvtk-files-")
  dir.create(dir)
  withr::defer(unlink(dir, recursive = TRUE), envir = env)
  dir
}

# Everything in `dir`, hidden files too.
all_files <- function(dir) sort(list.files(dir, all.files = TRUE, no.. = TRUE))

test_that("a regular file is replaced whole and keeps its mode and owner", {
  close_all()
  local_device(20, 20)
  dir <- local_dir()
  f <- file.path(dir, "private.png")
  writeLines("old", f)
  Sys.chmod(f, "0600", use_umask = FALSE)
  if (is_root()) system2("chown", c("nobody", shQuote(f)))
  before <- stat_of(f)
  rgl.snapshot(f)
  after <- stat_of(f)
  expect_true(is_png(f))
  expect_identical(after$mode, "600")
  expect_identical(after$owner, before$owner)
  expect_identical(after$type, "regular file")
  expect_false(identical(after$inode, before$inode))  # replaced, not overwritten in place
  expect_identical(all_files(dir), "private.png")
})

test_that("a hard-linked file is written in place: every name shows the new picture", {
  close_all()
  local_device(20, 20)
  dir <- local_dir()
  a <- file.path(dir, "a.png")
  b <- file.path(dir, "b.png")
  writeLines(strrep("old content that is longer than nothing ", 100), a)
  file.link(a, b)
  rgl.snapshot(a)
  expect_identical(stat_of(a)$inode, stat_of(b)$inode)
  expect_identical(stat_of(a)$links, 2L)
  expect_identical(dim(png::readPNG(b)), c(20L, 20L, 3L))  # cut to the new length
  rgl.postscript(b)
  expect_identical(stat_of(a)$inode, stat_of(b)$inode)
  expect_match(readLines(a, n = 1), "^%!PS")
  expect_identical(all_files(dir), c("a.png", "b.png"))
})

test_that("a symbolic link is followed and its target written; a dangling one creates it", {
  close_all()
  local_device(20, 20)
  dir <- local_dir()
  target <- file.path(dir, "target.png")
  writeLines("old", target)
  link <- file.path(dir, "link.png")
  file.symlink("target.png", link)
  rgl.snapshot(link)
  expect_identical(Sys.readlink(link), "target.png")
  expect_true(is_png(target))
  dangling <- file.path(dir, "dangling.png")
  file.symlink("made.png", dangling)
  rgl.snapshot(dangling)
  expect_identical(Sys.readlink(dangling), "made.png")
  expect_true(is_png(file.path(dir, "made.png")))
  expect_identical(all_files(dir), c("dangling.png", "link.png", "made.png", "target.png"))
})

test_that("any legal basename works: the temporary name does not grow it", {
  close_all()
  local_device(20, 20)
  dir <- local_dir()
  longest <- file.path(dir, paste0(strrep("x", 251), ".png"))  # 255 bytes
  rgl.snapshot(longest)
  expect_true(is_png(longest))
  rgl.snapshot(longest)  # and replaced
  expect_true(is_png(longest))
  rgl.postscript(sub("png$", "eps", longest))
  too_long <- file.path(dir, paste0(strrep("x", 252), ".png"))
  expect_error(rgl.snapshot(too_long), "argument 'filename'.*File name too long")
  expect_length(all_files(dir), 2L)
})

test_that("FIFOs are written directly, and one without a reader is an error at once", {
  dir <- local_dir()
  fifo <- file.path(dir, "fifo")
  expect_identical(system2("mkfifo", shQuote(fifo)), 0L)
  out <- file.path(dir, "read.png")
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "rgl.open(30, 20, offscreen = TRUE)",
    "t0 <- Sys.time()",
    sprintf("r <- tryCatch(rgl.snapshot('%s'), error = conditionMessage)", fifo),
    "cat('alone:', r, format(as.numeric(Sys.time() - t0, units = 'secs')), '\\n')",
    sprintf("system('cat %s > %s &')", fifo, out),
    "Sys.sleep(0.5)",
    sprintf("rgl.snapshot('%s')", fifo),
    "cat('done\\n')"
  ), timeout = 60)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "alone: cannot write the snapshot to .*fifo' \\(argument 'filename'\\): it is a FIFO that no process reads")
  seconds <- as.numeric(sub(".*reads ([0-9.e-]+).*", "\\1", res$output))
  expect_lt(seconds, 2)
  expect_true(wait_until(function() file.exists(out) && file.size(out) > 0, 5))
  expect_identical(dim(png::readPNG(out)), c(20L, 30L, 3L))
  expect_identical(stat_of(fifo)$type, "fifo")
})

test_that("a character device is written directly and stays one (as root: /dev/null)", {
  skip_if_not(is_root(), "mknod needs root")
  close_all()
  local_device(20, 20)
  dir <- local_dir()
  null <- file.path(dir, "null")
  expect_identical(system2("mknod", c(shQuote(null), "c", "1", "3")), 0L)  # /dev/null's numbers
  rgl.snapshot(null)
  rgl.postscript(null)
  expect_identical(stat_of(null)$type, "character special file")
  rgl.snapshot("/dev/null")
  expect_identical(stat_of("/dev/null")$type, "character special file")
  expect_identical(all_files(dir), "null")
})

test_that("block devices, sockets and directories are refused, naming the argument", {
  close_all()
  local_device(20, 20)
  dir <- local_dir()
  expect_error(rgl.snapshot(dir), "argument 'filename'.*is a directory")
  if (is_root()) {
    block <- file.path(dir, "block")
    expect_identical(system2("mknod", c(shQuote(block), "b", "7", "200")), 0L)
    expect_error(rgl.snapshot(block), "argument 'filename'.*it is a block device")
    expect_identical(stat_of(block)$type, "block special file")
  }
  python <- Sys.which("python3")
  if (nzchar(python)) {
    sock <- file.path(dir, "sock")
    system2(python, c("-c", shQuote(sprintf(
      "import socket; socket.socket(socket.AF_UNIX).bind('%s')", sock))))
    expect_error(rgl.snapshot(sock), "argument 'filename'.*it is a socket")
    expect_error(rgl.postscript(sock), "argument 'filename'.*it is a socket")
  }
})

test_that("a snapshot killed mid-write leaves nothing visible behind", {
  dir <- local_dir()
  frame <- file.path(dir, "frame.png")
  # Big, slowly compressed frames: most of the time is spent writing.
  script <- tempfile(fileext = ".R")
  writeLines(c(
    "library(rglvtk); options(rglvtk.display = 'private', rglvtk.png.compression = 9)",
    "rgl.open(1500, 1500, offscreen = TRUE)",
    "rgl.spheres(rnorm(200), rnorm(200), rnorm(200), radius = 0.2, color = rainbow(200))",
    sprintf("repeat rgl.snapshot('%s')", frame)
  ), script)
  for (signal in c(tools::SIGKILL, tools::SIGTERM)) {
    unlink(frame)
    pid <- as.integer(system(sprintf("'%s' --vanilla '%s' >/dev/null 2>&1 & echo $!",
                                     file.path(R.home("bin"), "Rscript"), script), intern = TRUE))
    expect_true(wait_until(function() file.exists(frame), 60))
    Sys.sleep(0.7)  # into the next frame's write
    tools::pskill(pid, signal)
    expect_true(wait_until(function() !process_exists(pid), 10))
    expect_identical(all_files(dir), "frame.png")
    expect_identical(dim(png::readPNG(frame)), c(1500L, 1500L, 3L))
  }
})

test_that("stale temporaries of dead processes go with the next snapshot, with or without O_TMPFILE", {
  for (env in list("RGLVTK_NO_O_TMPFILE=1", character())) {
    dir <- local_dir()
    dead <- as.integer(system("sh -c 'echo $$'", intern = TRUE))  # has exited
    stale <- file.path(dir, sprintf(".rglvtk-%d-abcdef", dead))
    fresh <- file.path(dir, sprintf(".rglvtk-%d-ghijkl", dead))  # might be a live writer's
    alive <- file.path(dir, sprintf(".rglvtk-%d-mnopqr", Sys.getpid()))
    other <- file.path(dir, ".rglvtk-notes")
    for (f in c(stale, fresh, alive, other)) writeLines("partial", f)
    Sys.setFileTime(c(stale, alive, other), Sys.time() - 3600)
    res <- run_r(c(
      "options(rglvtk.display = 'private')",
      "rgl.open(30, 20, offscreen = TRUE)",
      sprintf("rgl.snapshot('%s')", file.path(dir, "new.png")),
      sprintf("rgl.snapshot('%s')", file.path(dir, "new.png")),
      sprintf("rgl.postscript('%s')", file.path(dir, "new.eps"))
    ), env = env, timeout = 60)
    expect_identical(res$status, 0L, info = res$output)
    expect_identical(all_files(dir),
                     sort(c(basename(c(fresh, alive, other)), "new.eps", "new.png")))
    expect_true(is_png(file.path(dir, "new.png")))
  }
})

# The exporters write their files the same way (src/device/WholeFile.h).
# Each writer with the file name it is given; `movie3d()` names its file by
# `dir` and `movie`.
exporters <- list(
  obj = function(f) writeOBJ(f), ply = function(f) writePLY(f), stl = function(f) writeSTL(f),
  gltf = function(f) writeGLTF(f), glb = function(f) writeGLTF(f), vtp = function(f) writeVTK(f),
  vtm = function(f) writeVTK(f),
  # From the same view each time (a movie leaves the view at its last frame),
  # so that every write makes the same file.
  gif = function(f) {
    par3d(userMatrix = diag(4))
    movie3d(spin3d(), duration = 0.1, fps = 10, dir = dirname(f),
            movie = sub("\\.gif$", "", basename(f)), convert = TRUE, verbose = FALSE)
  })

test_that("the exporters keep a file's mode, follow symbolic links and write hard links in place", {
  close_all()
  local_device(20, 20)
  shade3d(cube3d(), color = "red")
  for (ext in names(exporters)) {
    dir <- local_dir()
    write <- exporters[[ext]]
    private <- file.path(dir, paste0("private.", ext))
    writeLines("old", private)
    Sys.chmod(private, "0600", use_umask = FALSE)
    write(private)
    expect_identical(stat_of(private)$mode, "600", label = ext)
    expect_gt(file.size(private), 4)
    target <- file.path(dir, paste0("target.", ext))
    writeLines("old", target)
    link <- file.path(dir, paste0("link.", ext))
    file.symlink(basename(target), link)
    write(link)
    expect_identical(Sys.readlink(link), basename(target), label = ext)
    expect_gt(file.size(target), 4)
    a <- file.path(dir, paste0("a.", ext))
    b <- file.path(dir, paste0("b.", ext))
    writeLines(strrep("old content ", 1e4), a)
    file.link(a, b)
    write(a)
    expect_identical(stat_of(a)$inode, stat_of(b)$inode, label = ext)
    expect_identical(readBin(b, "raw", 16), readBin(private, "raw", 16), label = ext)
    # Nothing but the files named (and a .vtm's directories of blocks).
    # (movie3d() removes its frames.)
    blocks <- if (ext == "vtm") c("a", "link", "private")
    expect_setequal(all_files(dir), c(basename(c(private, target, link, a, b)), blocks))
  }
  # The files are what VTK's readers read.
  for (ext in c("obj", "ply", "stl", "vtp", "vtm")) {
    f <- file.path(local_dir(), paste0("cube.", ext))
    exporters[[ext]](f)
    expect_gt(rglvtk:::rglvtk_test_read_with_vtk(f)$points, 0, label = ext)
  }
})

test_that("the exporters write into a FIFO, and one without a reader is an error at once", {
  dir <- local_dir()
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "rgl.open(20, 20, offscreen = TRUE); shade3d(cube3d())",
    sprintf("dir <- '%s'", dir),
    sprintf("exporters <- %s", paste(deparse(exporters), collapse = "\n")),
    "for (ext in names(exporters)) {",
    "  fifo <- file.path(dir, paste0('fifo.', ext)); system2('mkfifo', shQuote(fifo))",
    "  t0 <- Sys.time()",
    "  r <- tryCatch(exporters[[ext]](fifo), error = conditionMessage)",
    "  cat(ext, 'alone:', r, format(as.numeric(Sys.time() - t0, units = 'secs')), '\\n')",
    "  out <- file.path(dir, paste0('read-', ext))",
    "  system(sprintf('cat %s > %s &', shQuote(fifo), shQuote(out))); Sys.sleep(0.3)",
    "  exporters[[ext]](fifo)",
    "  for (k in 1:100) if (isTRUE(file.size(out) > 100)) break else Sys.sleep(0.05)",
    "  cat(ext, 'read', file.size(out) > 100, '\\n')",
    "}"
  ), timeout = 120)
  expect_identical(res$status, 0L, info = res$output)
  for (ext in names(exporters)) {
    expect_match(res$output, sprintf(
      "%s alone: cannot write the [a-zA-Z ]+ to '[^']*fifo\\.%s' \\(argument '(con|filename|movie)'\\): it is a FIFO that no process reads [0-9.e-]+ ",
      ext, ext), info = res$output)
    seconds <- as.numeric(sub(sprintf(".*%s alone: [^\n]*reads ([0-9.e-]+).*", ext), "\\1", res$output))
    # movie3d renders its frames first.
    expect_lt(seconds, if (ext == "gif") 10 else 2)
    expect_match(res$output, sprintf("%s read TRUE", ext))
    expect_identical(stat_of(file.path(dir, paste0("fifo.", ext)))$type, "fifo")
  }
})

test_that("the mesh readers refuse a FIFO by name instead of waiting for a writer", {
  dir <- local_dir()
  fifo <- file.path(dir, "mesh.obj")
  expect_identical(system2("mkfifo", shQuote(fifo)), 0L)
  res <- run_r(c(
    sprintf("fifo <- '%s'", fifo),
    "for (read in list(readOBJ, readSTL, readPLY)) {",
    "  cat('result:', tryCatch(read(fifo), error = conditionMessage), '\\n')",
    "}",
    "# A connection still reads one.",
    "system(sprintf('printf \"v 0 0 0\\\\nv 1 0 0\\\\nv 0 1 0\\\\nf 1 2 3\\\\n\" > %s &', fifo))",
    "m <- readOBJ(fifo(fifo))",
    "cat('triangles', ncol(m$it), '\\n')"
  ), timeout = 60)
  expect_identical(res$status, 0L, info = res$output)
  expect_identical(lengths(regmatches(res$output, gregexpr(
    "result: 'con' \\(\"[^\"]*mesh.obj\"\\): is a FIFO, not a regular file", res$output))), 3L)
  expect_match(res$output, "triangles 1")
})

test_that("a .vtm and its blocks are one set: a failed write leaves the old, a good one replaces it", {
  dir <- local_dir()
  script <- tempfile(fileext = ".R")
  writeLines(c(
    "library(rglvtk); options(rglvtk.display = 'private')",
    "rgl.open(20, 20, offscreen = TRUE)",
    sprintf("dir <- '%s'; f <- file.path(dir, 'a.vtm')", dir),
    "everything <- function() list.files(dir, all.files = TRUE, recursive = TRUE, include.dirs = TRUE, no.. = TRUE)",
    "sums <- function() { x <- everything(); x <- x[!dir.exists(file.path(dir, x))]",
    "  paste(x, tools::md5sum(file.path(dir, x)), collapse = ' ') }",
    "points3d(1:3, 1:3, 1:3); shade3d(cube3d()); lines3d(1:2, 1:2, 1:2); writeVTK(f)",
    "old <- sums(); clear3d()",
    # The new set's first block fits under the size limit, its second does not.
    "points3d(1, 2, 3); set.seed(1); points3d(rnorm(3e4), rnorm(3e4), rnorm(3e4))",
    "r <- tryCatch({ writeVTK(f); 'written' }, error = conditionMessage)",
    "cat('result:', r, '\\n')",
    "cat('same:', identical(sums(), old), '\\n')",
    "cat('names:', everything(), '\\n')",
    # Without the limit, one shape replaces the three: no stale blocks.
    "clear3d(); points3d(1, 2, 3); writeVTK(f)",
    "cat('after:', everything(), '\\n')"
  ), script)
  # A file size limit makes writes past 64 blocks fail (EFBIG) like a full disk.
  out <- system(sprintf("sh -c \"trap '' XFSZ; ulimit -f 64; '%s' --vanilla '%s'\" 2>&1",
                        file.path(R.home("bin"), "Rscript"), script), intern = TRUE)
  out <- paste(out, collapse = "\n")
  expect_match(out, "result: cannot write the VTK file to '[^']*/a/a_1\\.vtp' \\(argument 'filename'\\)",
               info = out)
  expect_match(out, "same: TRUE", info = out)
  expect_match(out, "names: a a.vtm a/a_0.vtp a/a_1.vtp a/a_2.vtp \n", fixed = TRUE, info = out)
  expect_match(out, "after: a a.vtm a/a_0.vtp $", info = out)
})

test_that("on a small tmpfs that fills up, every writer keeps the old file or writes it whole", {
  # Needs root (CI and the developers' machines run as root) and a kernel
  # that lets it mount; elsewhere test-snapshot.R's file-size limit stands in.
  mnt <- tempfile("tmpfs-")
  dir.create(mnt)
  on.exit({
    system2("umount", shQuote(mnt), stdout = FALSE, stderr = FALSE)
    unlink(mnt, recursive = TRUE)
  })
  mounted <- system2("mount", c("-t", "tmpfs", "-o", "size=1m", "tmpfs", shQuote(mnt)),
                     stdout = FALSE, stderr = FALSE) == 0
  skip_if_not(mounted, "cannot mount a tmpfs here")
  res <- run_r(c(
    "options(rglvtk.display = 'private', rglvtk.png.compression = 0)",
    "rgl.open(800, 800, offscreen = TRUE)",
    "rgl.surface(1:60, 1:60, outer(1:60, 1:60, function(a, b) sin(a / 5) * cos(b / 5)), color = 'red')",
    sprintf("d <- '%s'", mnt),
    "writeBin(raw(600 * 1024), file.path(d, 'filler'))",  # about 400 KB left
    "for (f in c('a.png', 'v.eps', 'v.pdf', 'v.svg', 'm.obj', 'm.ply', 'm.stl', 'm.gltf', 'm.vtp', 'm.vtm')) {",
    "  p <- file.path(d, f); writeLines('old content', p)",
    "  w <- switch(tools::file_ext(f), png = function() rgl.snapshot(p),",
    "    eps = function() rgl.postscript(p, 'eps'), pdf = function() rgl.postscript(p, 'pdf'),",
    "    svg = function() rgl.postscript(p, 'svg'), obj = function() writeOBJ(p),",
    "    ply = function() writePLY(p, format = 'ascii'), stl = function() writeSTL(p, ascii = TRUE),",
    "    gltf = function() writeGLTF(p), vtp = function() writeVTK(p), vtm = function() writeVTK(p))",
    "  r <- tryCatch({ w(); 'written' }, error = function(e) paste('error', conditionMessage(e)))",
    "  old <- identical(readLines(p, warn = FALSE), 'old content')",
    "  ok <- if (r == 'written') !old && file.size(p) > 100 else old && grepl(paste0(\"'\", d), r)",
    "  cat('RESULT', f, ok, '|', substr(r, 1, 60), '\\n')",
    "}",
    "cat('ENTRIES', sort(list.files(d, all.files = TRUE, no.. = TRUE)), '\\n')"), timeout = 300)
  expect_identical(res$status, 0L, info = res$output)
  lines <- grep("^RESULT", strsplit(res$output, "\n")[[1]], value = TRUE)
  expect_length(lines, 10L)
  for (l in lines) expect_match(l, "^RESULT \\S+ TRUE \\|", info = l)
  expect_true(any(grepl("^RESULT \\S+ TRUE \\| error", lines)))  # the disk did fill up
  # Nothing but the files named (a written .vtm brings its directory of blocks).
  entries <- strsplit(sub(".*ENTRIES ", "", grep("ENTRIES", strsplit(res$output, "\n")[[1]], value = TRUE)), " ")[[1]]
  expect_true(all(entries %in% c("a.png", "filler", "m.gltf", "m.obj", "m.ply", "m.stl", "m.vtm", "m.vtp",
                                 "m", "v.eps", "v.pdf", "v.svg")), info = paste(entries, collapse = " "))
})
