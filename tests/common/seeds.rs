//! Deterministic seeds in [−1, 1] (xorshift64*), so a failure replays: shared by the derivative tests that draw
//! random seed vectors (`#[path = "common/seeds.rs"] mod seeds;`).

pub struct Seeds(pub u64);

impl Seeds {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        2.0 * (bits as f64 / (1u64 << 53) as f64) - 1.0
    }
    pub fn vector(&mut self, n: usize) -> Vec<f64> {
        (0..n).map(|_| self.next()).collect()
    }
}
