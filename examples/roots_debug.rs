use resultant_toolkit::poly::parse_qpoly;
use resultant_toolkit::roots::{real_roots, Interval, Method, RootOptions};
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let p = parse_qpoly(&a[1], "x").unwrap();
    for m in [Method::Auto, Method::Exact] {
        let r = real_roots(
            &p,
            &Interval::real_line(),
            &RootOptions {
                method: m,
                ..Default::default()
            },
        )
        .unwrap();
        println!("{m:?} {:?}", r.stats);
        for x in &r.roots {
            println!("  {} m={} [{}, {}]", x.decimal, x.multiplicity, x.lo, x.hi);
        }
    }
}
