//! Independent jobs on worker threads, their results in index order.

use std::sync::atomic::{AtomicUsize, Ordering};

/// Runs `job(i)` for i in 0..n on `threads` workers; results in index order, whatever the
/// scheduling. Jobs are started in the order of `order` (a permutation of 0..n), e.g. longest
/// first.
pub fn parallel_map<T: Send>(
    order: &[usize],
    threads: usize,
    job: impl Fn(usize) -> T + Sync,
) -> Vec<T> {
    let n = order.len();
    let next = AtomicUsize::new(0);
    let mut done: Vec<(usize, T)> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads.clamp(1, n.max(1)))
            .map(|_| {
                scope.spawn(|| {
                    let mut out = Vec::new();
                    loop {
                        let k = next.fetch_add(1, Ordering::Relaxed);
                        if k >= n {
                            break out;
                        }
                        out.push((order[k], job(order[k])));
                    }
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().expect("a worker panicked"))
            .collect()
    });
    done.sort_by_key(|(i, _)| *i);
    done.into_iter().map(|(_, t)| t).collect()
}
