# What ./course demo shows (sourced by ./course): the newest chapter at its best.
# Chapter 05: the paper's dam break, 65,536 particles on 256^2 (chapter 05's main scene), the
# particles coloured by their speed (drag to push the liquid).
showcase_chapter=05
showcase_flags=(--scene chapters/05_pic_flip_liquid/scenes/dam_break.toml)
# Without a display: the first 0.2 s of the collapse (about 1,450 steps), a frame every 100 steps.
showcase_headless=(--until 0.2 --every 100)
