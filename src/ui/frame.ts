/** The one per-frame scheduler of the views: any number of requests in a frame become one call. */

/** A function called at most once per animation frame, however often it is requested. */
export interface FrameRequest {
  /** Asks for a call on the next animation frame (merged with any request already pending). */
  request: () => void;
  /** Drops a pending call; later requests schedule again. */
  cancel: () => void;
}

/** Schedules `fn` once on the next animation frame per burst of requests. */
export function onNextFrame(fn: () => void): FrameRequest {
  let frame = 0;
  const run = () => {
    frame = 0;
    fn();
  };
  return {
    request() {
      if (frame === 0) frame = requestAnimationFrame(run);
    },
    cancel() {
      cancelAnimationFrame(frame);
      frame = 0;
    },
  };
}
