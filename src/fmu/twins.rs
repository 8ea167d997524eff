//! Enumerations and their Integer twins when an importer writes every declared start value back (Simulink's FMU
//! block, Dymola): the twin written after the user's choice carries its start value and would undo the choice.

use serde::{Deserialize, Serialize};

/// One Enumeration/Integer pair's memory of which member chose a value other than the pair's start value.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct TwinChoice {
    chosen_by: Option<TwinMember>,
}

/// The member of a pair a value was set through.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum TwinMember {
    Enumeration,
    Integer,
}

impl TwinChoice {
    /// Whether a valid `value` set through `member` is to be applied: the start value set through one member
    /// does not undo a non-start value chosen through the other; any other write applies.
    pub fn admits(&mut self, member: TwinMember, value: i32, start: i32) -> bool {
        if value != start {
            self.chosen_by = Some(member);
            return true;
        }
        match self.chosen_by {
            Some(other) if other != member => false,
            _ => {
                self.chosen_by = None;
                true
            }
        }
    }
}

/// The pairs of the model, each with its memory (reset with the model at fmi2Reset).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Twins {
    pub road_class: TwinChoice,
    pub generator: TwinChoice,
    pub crg_border: TwinChoice,
    pub enveloping: TwinChoice,
}

#[cfg(test)]
mod tests {
    use super::TwinMember::{Enumeration, Integer};
    use super::*;

    const START: i32 = 1;

    #[test]
    fn the_partners_start_written_after_a_choice_is_ignored() {
        let mut t = TwinChoice::default();
        assert!(t.admits(Enumeration, 3, START));
        assert!(!t.admits(Integer, START, START));
        let mut t = TwinChoice::default();
        assert!(t.admits(Integer, 3, START));
        assert!(!t.admits(Enumeration, START, START));
    }

    #[test]
    fn the_same_member_can_set_the_start_again_and_then_the_partner_too() {
        let mut t = TwinChoice::default();
        assert!(t.admits(Enumeration, 3, START));
        assert!(t.admits(Enumeration, START, START));
        assert!(t.admits(Integer, START, START));
    }

    /// tire.enveloping's start is TandemCam (2): PointContact (1) chosen through either member survives the other's
    /// start written back after it, as Simulink and Dymola write it.
    #[test]
    fn the_point_contact_survives_the_tandem_cam_start_of_its_partner() {
        let start = crate::ride::tyre::Enveloping::default() as i32;
        let point_contact = crate::ride::tyre::Enveloping::PointContact as i32;
        assert_ne!(point_contact, start);
        for (chosen, other) in [(Enumeration, Integer), (Integer, Enumeration)] {
            let mut t = TwinChoice::default();
            assert!(t.admits(chosen, point_contact, start));
            assert!(!t.admits(other, start, start));
            assert!(t.admits(chosen, start, start), "the member that chose can set the start again");
        }
    }

    #[test]
    fn a_non_start_value_through_either_member_always_applies() {
        let mut t = TwinChoice::default();
        assert!(t.admits(Enumeration, 3, START));
        assert!(t.admits(Integer, 2, START));
        assert!(!t.admits(Enumeration, START, START));
    }
}
