//! Where the scalar sampler puts each sample: the caller's buffer, one reused sample handed to a
//! visitor, or either from a given sample on, once the lanes have handed out the ones before.

use super::plan::Sample;

/// Where the sampler writes sample k, and what happens once it is filled.
pub(super) trait Slots {
    fn slot(&mut self, k: usize) -> &mut Sample;
    fn filled(&mut self, k: usize);
}

/// Into a buffer the caller keeps, one slot per sample.
pub(super) struct Buffer<'a>(pub(super) &'a mut Vec<Sample>);

impl Slots for Buffer<'_> {
    #[inline]
    fn slot(&mut self, k: usize) -> &mut Sample {
        if k >= self.0.len() {
            self.0.resize(k + 1, Sample::default());
        }
        &mut self.0[k]
    }

    #[inline]
    fn filled(&mut self, _k: usize) {}
}

/// Into one reused sample, handed to a visitor.
pub(super) struct Visitor<F> {
    pub(super) sample: Sample,
    pub(super) visit: F,
}

impl<F: FnMut(&Sample)> Slots for Visitor<F> {
    #[inline]
    fn slot(&mut self, _k: usize) -> &mut Sample {
        &mut self.sample
    }

    #[inline]
    fn filled(&mut self, _k: usize) {
        (self.visit)(&self.sample);
    }
}

/// The slots of `inner` from sample `first` on: the samples before it are already out (the
/// lanes gave up after them), and the scalar sampler works them out again only for its warm
/// start.
pub(super) struct After<T> {
    first: usize,
    inner: T,
    discarded: Sample,
}

impl<T> After<T> {
    pub(super) fn new(first: usize, inner: T) -> Self {
        Self {
            first,
            inner,
            discarded: Sample::default(),
        }
    }
}

impl<T: Slots> Slots for After<T> {
    #[inline]
    fn slot(&mut self, k: usize) -> &mut Sample {
        if k < self.first {
            &mut self.discarded
        } else {
            self.inner.slot(k)
        }
    }

    #[inline]
    fn filled(&mut self, k: usize) {
        if k >= self.first {
            self.inner.filled(k);
        }
    }
}
