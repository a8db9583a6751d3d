dependencies:
  - name: three
    version: 0.160.0
    src: htmlwidgets/lib/three
    script: three.min.js
