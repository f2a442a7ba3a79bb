// The replay's controls: play/pause, a step scrubber and the rate. Moving
// the scrubber pauses the replay and seeks it (POST /api/control); the
// server then publishes the state at that step to every client.
import { control } from "./api.js";

const $ = (id) => document.getElementById(id);
const SEEK_DELAY_MS = 60;

export class ReplayControls {
  // onInfo(info): called with the server's state after each change.
  constructor(info, onInfo) {
    this.onInfo = onInfo;
    this.seekTimer = null;
    this.scrubbing = false;
    $("replay").hidden = false;
    const scrubber = $("scrubber");
    scrubber.min = String(info.first_step ?? 0);
    scrubber.max = String(info.last_step ?? 0);
    scrubber.addEventListener("input", () => this.scheduleSeek(Number(scrubber.value)));
    scrubber.addEventListener("change", () => this.seekNow(Number(scrubber.value)));
    $("play").addEventListener("click", () => this.send({ play: !this.playing }));
    $("rate").addEventListener("change", () => this.send({ rate: Number($("rate").value) }));
    this.show(info);
  }

  send(params) {
    return control(params).then((info) => this.show(info)).catch((e) => console.error(e));
  }

  scheduleSeek(step) {
    this.scrubbing = true;
    $("scrub-step").textContent = `${step} / ${$("scrubber").max}`;
    clearTimeout(this.seekTimer);
    this.seekTimer = setTimeout(() => this.seekNow(step), SEEK_DELAY_MS);
  }

  // Pauses and seeks; resolves with the server's state.
  seekNow(step) {
    clearTimeout(this.seekTimer);
    this.scrubbing = false;
    return this.send({ step, play: false });
  }

  show(info) {
    this.playing = info.playing;
    $("play").textContent = info.playing ? "Pause" : "Play";
    if (!this.scrubbing && info.step !== null) this.setStep(info.step);
    const rate = $("rate");
    if (Number(rate.value) !== info.rate) {
      if (![...rate.options].some((o) => Number(o.value) === info.rate)) {
        rate.add(new Option(String(info.rate)));
      }
      rate.value = String(info.rate);
    }
    this.onInfo(info);
  }

  // The step shown while playing.
  setStep(step) {
    if (this.scrubbing) return;
    $("scrubber").value = String(step);
    $("scrub-step").textContent = `${step} / ${$("scrubber").max}`;
  }
}
