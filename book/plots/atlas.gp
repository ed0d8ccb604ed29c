# One work-precision plot of the atlas (book/reference/atlas.md): the page's plot lines name
# figures/atlas-KEY.svg, and this draws the script tools/atlas wrote for that case,
# data/atlas-KEY.gp (datablocks of its runs, the Pareto front, the machine's label).
base = out
while (strstrt(base, "/") > 0) { base = substr(base, strstrt(base, "/") + 1, strlen(base)) }
key = substr(base, strlen("atlas-") + 1, strlen(base) - strlen(".svg"))
load data.'/atlas-'.key.'.gp'
