\\ PARI/GP loop for benches/peers/cli_batch.sh: every instance of `datafile` once through
\\ pg_full (op = "full") or pg_count (op = "count") of peer.gp, timed as a whole (getabstime),
\\ so that it can be compared with the wall clock of a `resultant-cli ... --batch` process.
\\ Usage: echo 'here="benches/peers"; datafile="x.gp"; op="full"; read("benches/peers/pari_loop.gp")' | gp -q
read(Str(here, "/peer_defs.gp"));
read(datafile);
{
  my(t = getabstime(), N = #inst);
  if (op == "full", for (i = 1, N, pg_full(inst[i])), for (i = 1, N, pg_count(inst[i])));
  print(Strprintf("%s %d instances %.1f ms", op, N, getabstime() - t));
}
