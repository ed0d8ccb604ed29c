# What ./course demo shows (sourced by ./course): the newest chapter at its best.
# Chapter 04: Zalesak's slotted disk as particles, four a cell, turning once and splatted each
# step by the paper's rasterizer into the density drawn (drag to push the particles).
showcase_chapter=04
showcase_flags=(--scene chapters/04_splatting/scenes/zalesak.toml --set particles_per_cell=4)
# Without a display: one whole revolution, a frame every 50 steps.
showcase_headless=(--until 6.283185307179586 --every 50)
