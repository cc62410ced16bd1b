# nested aliases of empty strings: billions of items that add nothing to a list's length (ran for minutes)
dimension: 2
spacing: 0.01
end_time: 0.01
petsc:
  xa: &a ["", "", "", "", "", "", "", "", ""]
  xb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
  xc: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
  xd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
  xe: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
  xf: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
  xg: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
  xh: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
  xi: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]
  xj: &j [*i, *i, *i, *i, *i, *i, *i, *i, *i]
walls:
  - {type: tank, min: [0, 0], max: [0.2, 0.2]}
fluid:
  - {min: [0, 0], max: [0.1, 0.1]}
