\\ PARI/GP side of the peer benchmarks (benches/peers/run.sh): times peer_defs.gp's pg_count and
\\ pg_full in blocks.
\\ Usage: echo 'datafile="x.gp"; outfile="x.pari.jsonl"; blk=100; here="benches/peers"; read("benches/peers/peer.gp")' | gp -q
read(Str(here, "/peer_defs.gp"));

pg_run() =
{
  my(N = #inst, cnt = vector(N), full = vector(N), t, dt, i1, reps);
  forstep (i0 = 1, N, blk,
    i1 = min(N, i0 + blk - 1);
    t = getabstime(); reps = 0;
    until (getabstime() - t >= 20 || reps >= 100,
      for (i = i0, i1, cnt[i] = pg_count(inst[i])); reps++);
    dt = getabstime() - t;
    write(outfile, Strprintf("{\"block\":%d,\"n\":%d,\"reps\":%d,\"count_us\":%.2f}", i0 - 1, i1 - i0 + 1, reps, dt*1000.0/(reps*(i1 - i0 + 1)))));
  forstep (i0 = 1, N, blk,
    i1 = min(N, i0 + blk - 1);
    t = getabstime(); reps = 0;
    until (getabstime() - t >= 20 || reps >= 100,
      for (i = i0, i1, full[i] = pg_full(inst[i])); reps++);
    dt = getabstime() - t;
    write(outfile, Strprintf("{\"block\":%d,\"n\":%d,\"reps\":%d,\"full_us\":%.2f}", i0 - 1, i1 - i0 + 1, reps, dt*1000.0/(reps*(i1 - i0 + 1)))));
  for (i = 1, N,
    write(outfile, Strprintf("{\"id\":%d,\"real_roots\":%d,\"full_real_roots\":%d,\"full_nb\":%d,\"full_nm\":%d}", inst[i][1], cnt[i], full[i][1], full[i][2], full[i][3])));
}

read(datafile);
pg_run();
