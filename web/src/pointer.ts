// One pointer drag: the window's pointer events from a pointerdown to the pointerup that ends it.

/** Where a drag listens (the window in the page; any EventTarget in the unit tests). */
export type PointerTarget = Pick<EventTarget, "addEventListener" | "removeEventListener">;

/**
 * Follow one drag on `target`: `move` runs on every pointermove until a pointerup (and, with
 * `cancel`, a pointercancel) removes the listeners and then runs `end` with that event.
 */
export function followPointer(
  target: PointerTarget,
  move: (e: PointerEvent) => void,
  end: (e: PointerEvent) => void = () => {},
  { cancel = false }: { cancel?: boolean } = {},
): void {
  const stops = cancel ? ["pointerup", "pointercancel"] : ["pointerup"];
  const onMove = (e: Event): void => move(e as PointerEvent);
  const onStop = (e: Event): void => {
    target.removeEventListener("pointermove", onMove);
    for (const type of stops) target.removeEventListener(type, onStop);
    end(e as PointerEvent);
  };
  target.addEventListener("pointermove", onMove);
  for (const type of stops) target.addEventListener(type, onStop);
}
