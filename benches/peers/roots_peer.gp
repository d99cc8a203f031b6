\\ PARI/GP side of the issue-18 root bench (benches/peers/roots_run.sh).
\\ Usage: echo 'datafile="roots.gp"; budget=200; read("roots_peer.gp")' | gp -q
\\ datafile holds a vector of [id, poly] (poly as a string in x). Per polynomial, at the default
\\ precision: polrootsreal(p) repeated until `budget` ms have passed (getabstime has 1 ms
\\ resolution); printed: id, microseconds per call, number of real roots, the roots (%.24e).
\\ Then the batch loop: every polynomial once, from its string (eval + polrootsreal), repeated
\\ 20 times; printed as "batch <microseconds per pass>".
v = read(datafile);
{
for (i = 1, #v,
  my(p = eval(v[i][2]), t0, reps = 0, r, s = "");
  t0 = getabstime();
  while (getabstime() - t0 < budget, polrootsreal(p); reps++);
  my(us = (getabstime() - t0) * 1000.0 / reps);
  r = polrootsreal(p);
  for (j = 1, #r, s = concat(s, Strprintf("%s%.24e", if (j > 1, ",", ""), r[j])));
  print(v[i][1], "\t", Strprintf("%.3f", us), "\t", #r, "\t", s));
}
{
my(t0 = getabstime(), passes = 20);
for (k = 1, passes, for (i = 1, #v, polrootsreal(eval(v[i][2]))));
print("batch\t", Strprintf("%.3f", (getabstime() - t0) * 1000.0 / passes));
}
quit;
