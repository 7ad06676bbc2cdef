# A disc in shotshaper's disc-file format (shotshaper/discs/*.yaml, read by
# shotshaper.projectile.DiscGolfDisc with yaml.load): written by the ringwing developers for
# the reader's tests, with made-up numbers (a flat plate's CL = sin 2a, CD = 0.08 + 2 sin^2 a,
# CM = 0.1 sin 2a rounded), in the layout shotshaper's own files use: comments, lists broken
# over lines, blank lines inside a list.  shotshaper's files are GPL-3.0 and are not shipped
# (docs/discs.md, benchmarks/discs_shotshaper.py reads them from a shotshaper checkout).

diameter: 0.211
J_xy: 3.755e-03
J_z: 7.465e-03
alpha: [-90,-60,-30,-10,
        -5,0,5,10,30,

        60,90]
Cd: [ 2.08, 1.58, 0.58, 0.1403,
 0.0952, 0.08, 0.0952, 0.1403, 0.58,

 1.58, 2.08 ]

Cl: [ 0.0, -0.866, -0.866, -0.342, -0.1736, 0.0, 0.1736, 0.342, 0.866, 0.866, 0.0 ]
Cm: [ 0.0, -0.0866, -0.0866, -0.0342,
 -0.01736, 0.0, 0.01736, 0.0342, 0.0866, 0.0866, 0.0 ]
