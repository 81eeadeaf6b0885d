# Table of contents. A chapter appears here once its notebook exists in notebooks/.
format: jb-book
root: book/intro
chapters:
  - file: book/scorecard
  - file: book/chapters/ch2_models
  - file: book/chapters/ch3_dampers
  - file: book/chapters/ch4_system
  - file: book/chapters/ch5_indices
  - file: book/chapters/ch6_optimization
  - file: book/chapters/ch7_stochastic
  - file: book/chapters/ch8_physical
  - file: book/api
