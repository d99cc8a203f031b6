\\ PARI/GP functions of the peer benchmarks (read by peer.gp and pari_loop.gp).
\\ Usage: gp -q -s 256M peer.gp  with the variables  datafile, outfile, blk  set before, e.g.
\\   echo 'datafile="x.gp"; outfile="x.pari.jsonl"; blk=100; read("peer.gp")' | gp -q
\\ Per instance, exactly (rational arithmetic):
\\   F1 = ag^2 (1 + y^2 + (J21 x y)^2) - (a1 + a2 y - a3 J21 x y)^2
\\   F2 = aa^2 (1 + x^2 + (J32 x y)^2) - (a3 + a2 x - a1 J32 x y)^2
\\   R  = polresultant(F1, F2, x)            (degree 8 in y)
\\ count: polsturm(R) (distinct real roots, certified).
\\ full:  polsturm(R), polrootsreal(R) at realprecision 19 (roots to ~1e-19 relative), then at
\\   each real root y*: x* = -S10(y*)/S11(y*) from the first subresultant
\\   S1 = (A1 B2 - A2 B1) x + (A1 C2 - A2 C1), gamma = gamma1 (1, y, -J21 x y),
\\   alpha = alpha3 (-J32 x y, x, 1), beta = gamma x alpha, k = k_alpha alpha + k_gamma gamma with
\\   k_alpha = -alpha.J.beta, k_gamma = -4 gamma.J.beta (k.beta = 0), and b or mirror from the
\\   sign of a.beta (floating point, 64-bit mantissa: not certified). Roots shared with S11
\\   (found by an exact gcd) are handled apart: spurious (x* = infinity) if S10 does not vanish
\\   there, else F1, F2 are proportional and every real root x of F1(., y*) is an orientation.
\\ Timing: getabstime() has 1 ms resolution, so instances are timed in blocks of `blk`, each
\\ block repeated until it has run for at least 20 ms (at most 100 times); the time per
\\ instance of a block is the total divided by (repetitions x block size).

default(realprecision, 19);

pg_setup(d) =
{
  my(J = d[2], a = d[3], b = d[4]);
  my(j21 = (J[2]-J[1])/(J[3]-J[1]), j32 = (J[3]-J[2])/(J[3]-J[1]));
  my(F1 = b[3]^2*(1 + y^2 + (j21*x*y)^2) - (a[1] + a[2]*y - a[3]*j21*x*y)^2);
  my(F2 = b[1]^2*(1 + x^2 + (j32*x*y)^2) - (a[3] + a[2]*x - a[1]*j32*x*y)^2);
  [F1, F2, j21, j32];
}

pg_count(d) =
{
  my(s = pg_setup(d));
  polsturm(polresultant(s[1], s[2], x));
}

pg_full(d) =
{
  my(s = pg_setup(d), F1 = s[1], F2 = s[2], j21 = s[3], j32 = s[4]);
  my(J = d[2], a = d[3], b = d[4]);
  my(R = polresultant(F1, F2, x), n = polsturm(R), rts = polrootsreal(R));
  if (#rts > n, rts = polrootsreal(R / gcd(R, R')));
  my(A1 = polcoef(F1, 2, x), B1 = polcoef(F1, 1, x), C1 = polcoef(F1, 0, x));
  my(A2 = polcoef(F2, 2, x), B2 = polcoef(F2, 1, x), C2 = polcoef(F2, 0, x));
  my(S11 = A1*B2 - A2*B1, S10 = A1*C2 - A2*C1);
  \\ roots where S11 vanishes too (exact gcd): there x* is not -S10/S11; if S10 vanishes as
  \\ well, F1(., y*) and F2(., y*) are proportional and each real root of F1(., y*) (or of F2
  \\ when F1 has no x^2 term there) is an orientation; otherwise x* = infinity (spurious).
  my(g = gcd(R, S11), sp = if (poldegree(g) > 0, polrootsreal(g), []));
  my(prop = poldegree(g) > 0 && poldegree(gcd(g, S10)) > 0);
  my(nb = 0, nm = 0, sol = List(), xsl);
  for (i = 1, #rts,
    my(yy = rts[i]);
    if (#sp && vecmin(abs(sp - yy)) <= 1e-12*(1 + abs(yy)),
      if (!prop, next);
      my(q = subst(F1, y, yy));
      if (abs(polcoef(q, 2)) <= 1e-12*(abs(polcoef(q, 1)) + abs(polcoef(q, 0))), q = subst(F2, y, yy));
      xsl = [real(r) | r <- polroots(q), abs(imag(r)) <= 1e-12*(1 + abs(r))],
      xsl = [-subst(S10, y, yy)/subst(S11, y, yy)]);
    for (m = 1, #xsl,
      my(xs = xsl[m], xy = xs*yy);
      my(g1 = b[3]/(a[1] + a[2]*yy - a[3]*j21*xy), gam = g1*[1, yy, -j21*xy]);
      my(al3 = b[1]/(a[3] + a[2]*xs - a[1]*j32*xy), alp = al3*[-j32*xy, xs, 1]);
      my(bet = [gam[2]*alp[3] - gam[3]*alp[2], gam[3]*alp[1] - gam[1]*alp[3], gam[1]*alp[2] - gam[2]*alp[1]]);
      my(ka = -(J[1]*alp[1]*bet[1] + J[2]*alp[2]*bet[2] + J[3]*alp[3]*bet[3]));
      my(kg = -4*(J[1]*gam[1]*bet[1] + J[2]*gam[2]*bet[2] + J[3]*gam[3]*bet[3]));
      my(k = ka*alp + kg*gam, ab = a[1]*bet[1] + a[2]*bet[2] + a[3]*bet[3]);
      if (b[2] == 0, nb++; nm++, if (sign(ab) == sign(b[2]), nb++, nm++));
      listput(sol, [yy, xs, alp, gam, bet, k])));
  [n, nb, nm, sol];
}

