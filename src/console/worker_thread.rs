//! The worker on its own thread: commands in, events and snapshots out, a panic caught
//! and reported (a child of `worker.rs`).

use std::panic::AssertUnwindSafe;
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use super::{IDLE_SNAPSHOT, SLICE, WORKER_THREAD, Worker, WorkerEvent};
use crate::console::command::{Command, Speed};
use crate::console::snapshot::Snapshot;
use crate::session::SessionEvent;

/// The UI's end of a worker thread.
pub struct WorkerHandle {
    /// Commands to the worker.
    pub commands: Sender<Command>,
    /// Events from the worker.
    pub events: Receiver<WorkerEvent>,
    /// The latest snapshot (taken by the UI; the worker replaces it).
    pub snapshot: Arc<Mutex<Option<Snapshot>>>,
    pub thread: JoinHandle<()>,
}

/// Runs `worker` on its own thread; snapshots at most every `frame` (every 100 ms at full
/// speed, where heavy panels need not follow each episode; every [`IDLE_SNAPSHOT`] while
/// idle, once the inbox is previewed), and at once after a request, an evaluation, a
/// command, or when the worker goes idle or wakes.
pub fn spawn(worker: Worker, frame: Duration) -> std::io::Result<WorkerHandle> {
    let (commands, command_rx) = std::sync::mpsc::channel();
    let (event_tx, events) = std::sync::mpsc::channel();
    let snapshot = Arc::new(Mutex::new(None));
    let slot = Arc::clone(&snapshot);
    let body = move || {
        let panic_tx = event_tx.clone();
        let result = std::panic::catch_unwind(AssertUnwindSafe(move || {
            worker_loop(worker, &command_rx, &event_tx, &slot, frame);
        }));
        if let Err(payload) = result {
            let message = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "the worker panicked".to_string());
            let _ = panic_tx.send(WorkerEvent::Panicked(message));
        }
    };
    let thread = std::thread::Builder::new()
        .name(WORKER_THREAD.to_string())
        .spawn(body)?;
    Ok(WorkerHandle {
        commands,
        events,
        snapshot,
        thread,
    })
}

fn worker_loop(
    mut worker: Worker,
    commands: &Receiver<Command>,
    events: &Sender<WorkerEvent>,
    slot: &Mutex<Option<Snapshot>>,
    frame: Duration,
) {
    let mut out = Vec::new();
    let mut published = Instant::now() - frame * 4;
    let mut was_idle = worker.idle();
    // Whether the last snapshot previewed an inbox request (more may wait their turn).
    let mut previewing = false;
    loop {
        let mut urgent = false;
        let first = if worker.idle() {
            match commands.recv_timeout(frame) {
                Ok(command) => Some(command),
                Err(RecvTimeoutError::Timeout) => None,
                Err(RecvTimeoutError::Disconnected) => return,
            }
        } else {
            match commands.try_recv() {
                Ok(command) => Some(command),
                Err(TryRecvError::Empty) => None,
                Err(TryRecvError::Disconnected) => return,
            }
        };
        if let Some(command) = first {
            urgent = true;
            worker.handle(command, &mut out);
            while let Ok(command) = commands.try_recv() {
                worker.handle(command, &mut out);
            }
        }
        if worker.ended() {
            publish(&mut worker, slot);
            for event in out.drain(..) {
                let _ = events.send(event);
            }
            // Wait for a load or the UI to go away.
            match commands.recv() {
                Ok(command) => {
                    worker.handle(command, &mut out);
                    continue;
                }
                Err(_) => return,
            }
        }
        worker.work(SLICE, &mut out);
        urgent |= out.iter().any(|e| {
            matches!(
                e,
                WorkerEvent::Session(event)
                    if matches!(**event, SessionEvent::RequestOpened(_) | SessionEvent::Evaluated(_))
            )
        });
        for event in out.drain(..) {
            let _ = events.send(event);
        }
        // Going idle or waking is shown at once; idle, nothing changes but the clocks.
        let idle = worker.idle();
        urgent |= idle != was_idle;
        was_idle = idle;
        let interval = if idle && !previewing {
            IDLE_SNAPSHOT.max(frame)
        } else if worker.speed == Speed::Max && !idle {
            frame.max(Duration::from_millis(100))
        } else {
            frame
        };
        if urgent || published.elapsed() >= interval {
            previewing = publish(&mut worker, slot);
            published = Instant::now();
        }
    }
}

/// Publishes a snapshot; whether it previewed an inbox request.
fn publish(worker: &mut Worker, slot: &Mutex<Option<Snapshot>>) -> bool {
    // One request previewed per snapshot: what the person sees is previewed within a few
    // frames, and the learner's pace does not depend on how often it files.
    let previewed = worker.preview_inbox(1) > 0;
    let snapshot = worker.snapshot();
    if let Ok(mut slot) = slot.lock() {
        *slot = Some(snapshot);
    }
    previewed
}
