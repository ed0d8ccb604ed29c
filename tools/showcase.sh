# What ./course demo shows (sourced by ./course): the newest chapter at its best.
# Chapter 01: Zalesak's slotted disk turning once, carried by BFECC, the most accurate scheme.
showcase_chapter=01
showcase_flags=(--scene chapters/01_advection/scenes/zalesak.toml --set scheme=bfecc)
# Without a display: one whole revolution, a frame every 100 steps.
showcase_headless=(--until 6.283185307179586 --every 100)
