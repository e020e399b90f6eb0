//! Optimisation: a generic mixed-integer genetic algorithm and NSGA-II
//! ([`ga`], no physics and no FMI in it) and the paper's spring-design
//! problem on top of the model ([`spring`]).

pub mod ga;
pub mod spring;

pub use ga::{minimise, pareto, Evaluation, Generation, Individual, Kind, Outcome, Settings};
pub use spring::{Constraint, DesignVariable, Limits, Objective, Problem, SpringEvaluation};
